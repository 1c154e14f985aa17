base: base.yaml
parameters:
  - key: duration
    uniform: [0.1, 0.2, 0.3]
