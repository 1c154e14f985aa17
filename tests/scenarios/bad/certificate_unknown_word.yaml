# expect: bad/certificate_unknown_word.yaml:21:16: metrics.certificate: unknown value 'exact' (expected one of: off, radius, full)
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
metrics:
  certificate: exact
