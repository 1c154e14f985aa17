base: base.yaml
samples: 3
parameters:
  - key: duration
    values: [1]
