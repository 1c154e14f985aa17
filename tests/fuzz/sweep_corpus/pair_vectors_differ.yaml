base: base.yaml
parameters:
  - key: controller.beta
    uniform: [[1, 2, 3], [4, 5]]
