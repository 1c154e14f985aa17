name: 'tagged'
duration: !!float 1
control_period: "1e-3"
plant: {type: !!str model, model: paper}
initial_state: {q: [0x0, 0o0, +0.0]}
trajectory: {type: circle, radius: .2, period: 1e1}
controller: {type: saturated, model: paper, alpha: [11, 1.7, 6], beta: [40, 30, 30], K_c: [1, 2, 0.1], R_c: [0.4, 0.11, 0.5]}
