base: base.yaml
free: [controller.beta]
