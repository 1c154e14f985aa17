base: base.yaml
parameters:
  - key: controller.alpha
    values: [[1, 2]]
