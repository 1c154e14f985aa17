# expect: bad/encoder_counts_zero.yaml:8:28: plant.sensors.counts_per_revolution: must be at least 1 (omit it for none)
duration: 1.0
control_period: 1.0e-3
plant:
  type: bullet
  model: urdf
  sensors:
    counts_per_revolution: 0
initial_state:
  q: [0.0, 0.0, 0.0]
trajectory:
  type: circle
  radius: 0.2
  period: 10.0
controller:
  type: saturated
  model: urdf
  alpha: [11.0, 1.7, 6.0]
  beta: [40.0, 30.0, 30.0]
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
