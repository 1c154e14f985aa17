base: base.yaml
free:
  controller.beta: {min: [10.0, 10.0, 10.0], max: [160.0, 120.0, 120.0]}
objective: fastest
