base: base.yaml
seed: 1e16
samples: 2
parameters:
  - key: duration
    uniform: [0.1, 0.2]
