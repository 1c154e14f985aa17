duration: 3.0
plant: {type: model, model: paper}
initial_state:
  q: [0.0, 0.0, 0.5]
trajectory:
  type: waypoints
  times: [0.0, 1.0, 2.5]
  q: [[0.0, 0.0, 0.5], [0.3, -0.2, 1.0], [0.1, 0.1, 0.8]]
  velocities: [[0.0, 0.0, 0.0], [0.2, 0.0, -0.1], [0.0, 0.0, 0.0]]
controller:
  type: saturated
  model: paper
  alpha: [11.0, 1.7, 6.0]
  beta: [40.0, 30.0, 30.0]
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
#--set trajectory.times=[0, 0.5, 0.4]
