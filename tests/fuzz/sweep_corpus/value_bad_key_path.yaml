base: base.yaml
parameters:
  - key: controller..alpha
    values: [1]
  - key: 'controller.alpha[9]'
    values: [1]
