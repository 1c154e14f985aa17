base: base.yaml
parameters:
  - key: duration
    log_uniform: [0, 1]
