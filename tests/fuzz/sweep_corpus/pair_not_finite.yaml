base: base.yaml
parameters:
  - key: duration
    uniform: [.nan, .inf]
  - key: controller.beta
    uniform: [[1e308, 1, 1], [1.7e308, 2, 2]]
