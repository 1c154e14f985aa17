base: base.yaml
samples: 1e7
parameters:
  - key: duration
    values: [0.1, 0.2]
  - key: metrics.settle_time
    uniform: [0, 0.1]
