base: base.yaml
free:
  controller.alpha: {min: [1, 0.5, 1], max: [18, 3, 7]}
  controller.R_c: {min: [0.1, 0.05, 0.1], max: [1, 0.5, 1]}
objective: rms_error_after_settle
budget: 1e5
seed: 9e15
