base: base.yaml
parameters:
  - key: duration
    normal: [one, 0x10]
