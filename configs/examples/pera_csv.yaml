# The same kind of motion from a file: pera_csv.csv has the time column t_s and one column per
# joint, named by the PERA's joints (the paper's model has the PERA's names), relative to this
# file's folder.
name: pera_csv
duration: 20.0
plant:
  type: model
  model: paper
initial_state:
  q: [0.0, 0.0, 0.5]
trajectory:
  type: csv
  file: pera_csv.csv
controller:
  type: saturated
  model: paper
  alpha: [11.0, 1.7, 6.0]
  beta: [40.0, 30.0, 30.0]
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
metrics:
  settle_time: 5.0
output:
  snapshots: false
  figures: false
