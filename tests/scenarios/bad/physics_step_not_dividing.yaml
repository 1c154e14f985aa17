# expect: bad/physics_step_not_dividing.yaml:7:17: plant.physics_step: must divide the control period (0.001 s) into a whole number of steps (3.33333 here)
duration: 1.0
control_period: 1.0e-3
plant:
  type: bullet
  model: urdf
  physics_step: 3.0e-4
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
