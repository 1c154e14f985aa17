base: nothing.yaml
parameters:
  - key: duration
    values: [1]
