duration: 1.0
plant: {type: model, model: paper, substep: 1.0e-4}
initial_state: {q: [0.1, 0.1, 0.1], q_dot: [0, 0, 0]}
trajectory: {type: circle, radius: 0.2, period: 10}
controller:
  type: unsaturated
  model: paper
  K_I: [100, 20, 40]
  K_c: [1, 2, 0.1]
  R_c: [0.4, 0.11, 0.5]
  x_c0: [0.0, 0.1, 0.0]
