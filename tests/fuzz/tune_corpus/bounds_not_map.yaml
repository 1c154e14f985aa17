base: base.yaml
free:
  controller.beta: [10, 20]
