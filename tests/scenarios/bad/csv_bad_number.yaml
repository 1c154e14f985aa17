# expect: waypoints_bad_number.csv:4: column 3: expected a number, got '0.2x'
duration: 1.0
plant:
  type: model
  model: paper
initial_state:
  q: [0.0, 0.0, 0.0]
trajectory:
  type: csv
  file: tests/scenarios/waypoint_csv/waypoints_bad_number.csv
controller:
  type: saturated
  model: paper
  alpha: [11.0, 1.7, 6.0]
  beta: [40.0, 30.0, 30.0]
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
