# expect: bad/waypoints_times_on_hold.yaml:11:10: trajectory.times: belongs to trajectory types 'waypoints' and 'cartesian_waypoints'
duration: 1.0
plant:
  type: model
  model: paper
initial_state:
  q: [0.0, 0.0, 0.0]
trajectory:
  type: hold
  q: [0, 0, 0]
  times: [0.0, 0.5]
controller:
  type: saturated
  model: paper
  alpha: [11.0, 1.7, 6.0]
  beta: [40.0, 30.0, 30.0]
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
