base: base.yaml
free:
  controller.beta: {min: [0, -1, 10], max: [20, 20, .inf]}
