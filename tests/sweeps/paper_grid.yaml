# A small sweep for the tests: a grid of two alphas times three random forearm inertias of the
# plant, 2 s runs (base: the paper's simulation, shortened).
base: short_paper.yaml
seed: 11
samples: 3
parameters:
  - key: controller.alpha
    values: [[11, 1.7, 6], [9, 1.5, 5]]
  - key: plant.parameters.I3
    log_uniform: [0.01, 0.04]
