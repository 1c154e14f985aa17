base: base.yaml
seed: 7
samples: 4
parameters:
  - key: plant.parameters.I3
    uniform: [0.01, 0.04]
  - key: controller.beta
    log_uniform: [[10, 10, 10], [100, 80, 80]]
  - key: plant.sensors.noise_std
    normal: [0, 1e-4]
