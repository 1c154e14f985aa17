base: base.yaml
parameters:
  - key: duration
    normal: [1, -1]
