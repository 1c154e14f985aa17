base: base.yaml
parameters:
  - key: duration
    choice: [1, 2]
