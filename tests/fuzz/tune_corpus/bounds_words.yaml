base: base.yaml
free:
  controller.beta: {min: [ten, 10, 10], max: [20, 20, 20]}
