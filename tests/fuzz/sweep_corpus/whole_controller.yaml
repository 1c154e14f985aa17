base: base.yaml
parameters:
  - key: controller
    values:
      - {type: saturated, model: paper, alpha: [11, 1.7, 6], beta: [40, 30, 30], K_c: [1, 2, 0.1], R_c: [0.4, 0.11, 0.5]}
      - {type: unsaturated, model: paper, K_I: [100, 20, 40], K_c: [1, 2, 0.1], R_c: [0.4, 0.11, 0.5]}
