base: base.yaml
parameters:
  - key: controller.alpha
    values: &v [[11, 1.7, 6], [10, 1.6, 5]]
  - key: controller.beta
    values: *v
