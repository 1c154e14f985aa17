duration: 1.0
plant: {type: model, model: paper}
initial_state: {q: [0, 0, 0]}
trajectory: {type: circle, radius: 0.2, period: 10}
controller: {type: pd_gravity, model: paper, K_p: [1, 2], K_d: [-1, 0, 0], velocity_cutoff: 5, alpha: [1, 1, 1], x_c0: [0, 0, 0]}
