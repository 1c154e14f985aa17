duration: 1.0
plant: {type: model, model: paper, sensors: {noise_std: [0, 0]}}
initial_state: {q: [0, 0, 0, 0], q_dot: [0]}
trajectory: {type: hold, q: []}
controller: {type: saturated, model: paper, alpha: [11, 1.7, 6, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], beta: [40, 30], K_c: [1, 2, 0.1], R_c: [0.4, 0.11, 0.5], x_c0: [0, 0]}
torque_limits: [1, 2]
