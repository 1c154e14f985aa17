duration: 0.5
control_period: 1.0e-3
plant:
  type: bullet
  physics_step: 2.5e-4
  integrator: euler
  collision_shapes: true
  joint_limits: true
  friction:
    viscous: [0.1, 0.1, 0.1]
    coulomb: [0.05, 0.0, 0.05]
    coulomb_velocity: 0.02
initial_state:
  q: [0.0, 0.0, 0.0]
trajectory:
  type: circle
  radius: 0.2
  period: 10.0
  approach_duration: 0.25
controller:
  type: saturated
  model: urdf
  alpha: [11.0, 1.7, 6.0]
  beta: [40.0, 30.0, 30.0]
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
