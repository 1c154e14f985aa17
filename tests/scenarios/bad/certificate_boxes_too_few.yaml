# expect: bad/certificate_boxes_too_few.yaml:21:22: budget.certificate_boxes: must be in [1000, 1e+15] (not 10)
duration: 1.0
control_period: 1.0e-3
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
budget:
  certificate_boxes: 10
