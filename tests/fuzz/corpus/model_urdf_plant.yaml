name: urdf-model.1
duration: 2.0
control_period: 5.0e-4
plant:
  type: model
  model: urdf
  urdf: assets/pera/pera.urdf
  substep: 2.5e-4
  joint_limits: true
initial_state:
  q: [0.1, -0.2, 0.3]
  q_dot: [0.0, 0.5, 0.0]
trajectory:
  type: circle
  radius: 0.15
  period: 5.0
controller:
  type: saturated
  model: urdf
  urdf: assets/pera/pera.urdf
  alpha: [11.0, 1.7, 6.0]
  beta: [40.0, 30.0, 30.0]
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
  x_c0: [0.01, 0.0, -0.01]
torque_limits: [10.0, 3.0, 7.0]
