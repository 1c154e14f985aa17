duration: 1.0
plant: {type: model, model: paper}
initial_state: {q: [0, 0, 0]}
trajectory: {type: hold, q: [0, 0, 0], radius: 0.2, period: 1}
controller: {type: unsaturated, model: paper, K_I: [1, 1, 1], alpha: [11, 1.7, 6], beta: [40, 30, 30], K_c: [1, 2, 0.1], R_c: [0.4, 0.11, 0.5]}
