base: base.yaml
parameters:
  - key: controller.alphx
    values: [1]
