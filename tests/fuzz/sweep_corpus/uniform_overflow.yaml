base: base.yaml
parameters:
  - key: plant.parameters.I3
    uniform: [-1.7e308, 1.7e308]
