base: base.yaml
seed: seven
parameters:
  - key: duration
    values: [1]
