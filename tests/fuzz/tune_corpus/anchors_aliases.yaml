base: base.yaml
free:
  controller.beta: &b {min: [10, 10, 10], max: [20, 20, 20]}
  controller.K_c: *b
variations: [&v {duration: 0.3}, *v]
