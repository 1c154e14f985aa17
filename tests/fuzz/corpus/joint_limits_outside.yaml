duration: 1.0
plant: {type: model, model: urdf}
initial_state: {q: [0, 3.5, 0]}
trajectory: {type: hold, q: [0, 0, -4]}
controller: {type: saturated, model: urdf, alpha: [11, 1.7, 6], beta: [40, 30, 30], K_c: [1, 2, 0.1], R_c: [0.4, 0.11, 0.5]}
