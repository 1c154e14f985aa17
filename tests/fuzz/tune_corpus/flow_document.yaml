{base: base.yaml, free: {controller.K_c: {min: [1, 1, 0.1], max: [2, 2, 0.2]}}, budget: 2}
