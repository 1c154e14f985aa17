# expect: bad/unknown_plant_type.yaml:5:9: plant.type: unknown value 'magic' (expected one of: model, bullet, mujoco)
duration: 1.0
control_period: 1.0e-3
plant:
  type: magic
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
