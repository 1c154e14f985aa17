base: base.yaml
parmeters: []
