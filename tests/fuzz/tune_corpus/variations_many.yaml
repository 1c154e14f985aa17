base: base.yaml
free:
  controller.beta: {min: [10.0, 10.0, 10.0], max: [160.0, 120.0, 120.0]}
variations:
  - {plant.friction.viscous: [0.05, 0.05, 0.05]}
  - {plant.sensors.delay_ticks: 1, plant.parameters.I3: 0.02}
  - {duration: 0.3}
  - {trajectory: {type: csv, file: pera_csv.csv}}
  - {plant.model: urdf}
