base: .
parameters:
  - key: duration
    values: [1]
