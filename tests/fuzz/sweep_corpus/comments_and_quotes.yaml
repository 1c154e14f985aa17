# a comment
base: 'base.yaml'  # quoted
parameters:
  - key: "metrics.settle_time"
    values: [0.05, !!float 0.1]
