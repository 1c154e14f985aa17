base: base.yaml
parameters:
  - key: trajectory
    values: [{type: csv, file: pera_csv.csv}, {type: circle, radius: 0.1, period: 5}]
