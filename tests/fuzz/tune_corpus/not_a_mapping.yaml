[base.yaml]
