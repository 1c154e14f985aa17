base: base.yaml
budget: 3
