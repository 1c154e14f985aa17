base: base.yaml
free: {}
