duration: 1.0
plant: {type: model, model: paper}
initial_state: {q_offset_from_desired: [0.1, 0, 0], q_dot: [0, 1, 0]}
trajectory: {type: circle, radius: 0.2, period: 10, approach_duration: 0.5}
controller: {type: saturated, model: paper, alpha: [11, 1.7, 6], beta: [40, 30, 30], K_c: [1, 2, 0.1], R_c: [0.4, 0.11, 0.5]}
