base: base.yaml
parameters:
  - duration
