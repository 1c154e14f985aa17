base: tune.yaml
free:
  controller.beta: {min: [1, 1, 1], max: [2, 2, 2]}
