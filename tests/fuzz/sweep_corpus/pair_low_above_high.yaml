base: base.yaml
parameters:
  - key: duration
    uniform: [0.2, 0.1]
