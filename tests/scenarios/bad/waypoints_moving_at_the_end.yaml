# expect: bad/waypoints_moving_at_the_end.yaml:12:27: trajectory.velocities[1]: must be zero: the trajectory holds still after the last waypoint
duration: 1.0
plant:
  type: model
  model: paper
initial_state:
  q: [0.0, 0.0, 0.0]
trajectory:
  type: waypoints
  times: [0.0, 0.5]
  q: [[0, 0, 0], [0.1, 0.1, 0.1]]
  velocities: [[0, 0, 0], [0.1, 0, 0]]
controller:
  type: saturated
  model: paper
  alpha: [11.0, 1.7, 6.0]
  beta: [40.0, 30.0, 30.0]
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
