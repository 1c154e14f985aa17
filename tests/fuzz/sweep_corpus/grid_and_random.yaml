base: base.yaml
seed: 0
samples: 2
parameters:
  - key: controller.alpha
    values: [[11, 1.7, 6]]
  - key: plant.parameters.I3
    log_uniform: [0.01, 0.04]
