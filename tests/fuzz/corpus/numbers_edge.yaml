duration: 1e308
control_period: 1e-308
plant: {type: model, model: paper, substep: 4.9e-324}
initial_state: {q: [-0, .inf, nan]}
trajectory: {type: circle, radius: 1_000, period: 0x10}
controller: {type: saturated, model: paper, alpha: [1.7976931348623157e308, 1, 1], beta: [1e-320, 1, 1], K_c: [1, 2, 0.1], R_c: [0.4, 0.11, 0.5]}
metrics: {settle_time: -1e-300}
