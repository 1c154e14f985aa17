# Joint waypoints on the paper's PERA model (plant and controller), the saturated law with the
# paper's simulation gains: a C2 spline through five postures, at rest at the first and the last
# (docs/trajectories.md), then holding the last one.
name: pera_waypoints
duration: 20.0
plant:
  type: model
  model: paper
initial_state:
  q: [0.0, 0.0, 0.5]       # rad: the first waypoint, so the run starts on the trajectory
trajectory:
  type: waypoints
  times: [0.0, 3.0, 6.0, 9.0, 12.0]                # s
  q: [[0.0, 0.0, 0.5], [0.3, 0.3, 1.0], [0.0, 0.5, 1.4], [-0.3, 0.2, 1.0], [0.0, 0.0, 0.8]]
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
