base: sweep.yaml
parameters:
  - key: duration
    values: [1]
