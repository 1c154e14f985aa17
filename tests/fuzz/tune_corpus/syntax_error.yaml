base: base.yaml
free: {controller.beta: {min: [1, 2, 3], max: [4, 5, 6]}
