base: base.yaml
parameters:
  - key: duration
    values: [0.1]
parameters:
  - key: duration
    values: [0.3]
