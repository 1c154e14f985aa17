base: base.yaml
parameters:
  - key: duration
    key: metrics.settle_time
    values: [0.1]
