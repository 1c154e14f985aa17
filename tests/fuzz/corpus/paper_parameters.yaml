duration: 1.0
plant:
  type: model
  model: paper
  parameters: {g: 9.81, L1: 0.3, L2: 0.25, m1: 1.5, m2: 0.8, I1: 0.01, I2: 0.02, I3: 0.005}
initial_state:
  q_offset_from_desired: [0.05, 0.05, 0.05]
trajectory: {type: circle, radius: 0.1, period: 4.0}
controller:
  type: saturated
  model: paper
  parameters:
    L2: 0.25
    m2: 0.9
  alpha: [11.0, 1.7, 6.0]
  beta: [40.0, 30.0, 30.0]
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
