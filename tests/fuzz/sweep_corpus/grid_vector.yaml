base: base.yaml
parameters:
  - key: controller.alpha
    values: [[11, 1.7, 6], [9, 1.5, 5]]
