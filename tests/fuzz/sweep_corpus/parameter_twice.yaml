base: base.yaml
parameters:
  - key: duration
    values: [1]
  - key: duration
    values: [2]
