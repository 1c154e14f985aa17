base: base.yaml
free:
  controller.beta: {min: [10, 10, 10], max: [20, 20, 20]}
  controller.beta: {min: [30, 30, 30], max: [40, 40, 40]}
