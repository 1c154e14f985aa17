# expect: bad/waypoints_time_not_increasing.yaml:10:21: trajectory.times[2]: must be after the previous time (0.5 s)
duration: 1.0
plant:
  type: model
  model: paper
initial_state:
  q: [0.0, 0.0, 0.0]
trajectory:
  type: waypoints
  times: [0.0, 0.5, 0.5]
  q: [[0, 0, 0], [0.1, 0.1, 0.1], [0.2, 0.2, 0.2]]
controller:
  type: saturated
  model: paper
  alpha: [11.0, 1.7, 6.0]
  beta: [40.0, 30.0, 30.0]
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
