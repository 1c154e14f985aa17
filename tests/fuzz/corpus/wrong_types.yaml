name: [a]
duration: {a: 1}
control_period: [1e-3]
plant: {type: [model], model: paper, joint_limits: yes}
initial_state: {q: 0}
trajectory: {type: circle, radius: [0.2], period: ten}
controller: {type: saturated, model: paper, alpha: {a: 1}, beta: 40, K_c: [a, b, c], R_c: [[1], [2], [3]]}
output: {dir: [], figures: 1}
