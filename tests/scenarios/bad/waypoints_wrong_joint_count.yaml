# expect: bad/waypoints_wrong_joint_count.yaml:11:18: trajectory.q[1]: expected a list of 3 numbers (one per joint), got 2
duration: 1.0
plant:
  type: model
  model: paper
initial_state:
  q: [0.0, 0.0, 0.0]
trajectory:
  type: waypoints
  times: [0.0, 0.5]
  q: [[0, 0, 0], [0.1, 0.1]]
controller:
  type: saturated
  model: paper
  alpha: [11.0, 1.7, 6.0]
  beta: [40.0, 30.0, 30.0]
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
