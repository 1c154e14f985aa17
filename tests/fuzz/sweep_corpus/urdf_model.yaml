base: base.yaml
parameters:
  - key: plant.model
    values: [urdf, paper]
