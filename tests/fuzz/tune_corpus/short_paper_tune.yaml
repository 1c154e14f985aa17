base: base.yaml
free:
  controller.beta: {min: [10.0, 10.0, 10.0], max: [160.0, 120.0, 120.0]}
  controller.K_c: {min: [0.25, 0.5, 0.025], max: [4.0, 8.0, 0.4]}
objective: max_abs_error_after_settle
variations:
  - {plant.parameters.I3: 0.03}
budget: 30
seed: 2
