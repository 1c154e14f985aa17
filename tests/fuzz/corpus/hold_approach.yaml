duration: 3.0
plant: {type: model, model: urdf, joint_limits: false}
initial_state:
  q: [0.0, 0.0, 0.0]
trajectory:
  type: hold
  q: [0.5, -0.5, 1.0]
  approach_duration: 1.5
controller:
  type: unsaturated
  model: paper
  K_I: [100.0, 20.0, 40.0]
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
metrics: {settle_time: 2.0}
