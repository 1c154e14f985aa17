base: base.yaml
parameters:
  - key: duration
    values: [0.1, 0.2]
  - key: controller.R_c
    values: [[0.4, 0.11, 0.5], [0.2, 0.1, 0.3]]
