base: base.yaml
free:
  duration: {min: [1], max: [2]}
  controller.betx: {min: [1, 1, 1], max: [2, 2, 2]}
