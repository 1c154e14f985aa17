duration: 1.0
plant:
  type: model
  model: paper
initial_state:
  q: [0.0, 0.0, 0.0]
trajectory:
  type: circle
  radius: 0.2
  period: 10.0
controller:
  type: saturated
  model: paper
  alpha: [11.0, 1.7, 6.0]
  beta: [40.0, 30.0, 30.0]
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
metrics: {settle_time: 1.0}
output: {decimation: 0}
