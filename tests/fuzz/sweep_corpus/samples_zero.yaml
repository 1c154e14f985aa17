base: base.yaml
samples: 0
parameters:
  - key: duration
    uniform: [0.1, 0.2]
