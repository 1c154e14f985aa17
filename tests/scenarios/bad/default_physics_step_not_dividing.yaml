# expect: bad/default_physics_step_not_dividing.yaml:5:3: plant.physics_step: must divide the control period (0.0015 s) into a whole number of steps (1.5 here, with the default 0.001 s: set it)
duration: 1.5
control_period: 1.5e-3
plant:
  type: bullet
  model: urdf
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
