base: base.yaml
parameters: []
