duration: 1.0
plant: {type: model, model: paper}
initial_state: {q: &zeros [0.0, 0.0, 0.0], q_dot: *zeros}
trajectory: {type: circle, radius: 0.2, period: 10.0}
controller:
  type: saturated
  model: paper
  alpha: [11.0, 1.7, 6.0]
  beta: &beta [40.0, 30.0, 30.0]
  K_c: &kc [1.0, 2.0, 0.1]
  R_c: *kc
  x_c0: *zeros
<<: {name: merged}
