base: base.yaml
parameters: {key: duration, values: [1]}
