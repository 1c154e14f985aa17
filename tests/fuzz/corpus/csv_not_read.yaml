duration: 1.0
plant: {type: model, model: paper}
initial_state: {q: [0.0, 0.0, 0.0]}
trajectory: {type: csv, file: /dev/zero}
controller: {type: unsaturated, model: paper, K_I: [1, 1, 1], K_c: [1, 1, 1], R_c: [1, 1, 1]}
