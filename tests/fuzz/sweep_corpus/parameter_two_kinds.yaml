base: base.yaml
parameters:
  - key: duration
    values: [1]
    uniform: [0.1, 0.2]
