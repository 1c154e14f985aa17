# expect: bad/payload_on_paper_plant.yaml:6:12: plant.payload: needs a URDF plant (the paper's analytic model's masses are plant.parameters)
duration: 1.0
plant:
  type: model
  model: paper
  payload: {mass: 0.5}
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
