base: base.yaml
parameters:
  - key: duration
