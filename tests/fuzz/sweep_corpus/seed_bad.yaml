base: base.yaml
seed: -1.5
parameters:
  - key: duration
    uniform: [0.1, 0.2]
