duration: 1.0
plant:
  type: model
  model: paper
  sensors: {counts_per_revolution: 1099511627777, seed: -1, delay_ticks: 1001}
initial_state: {q: [0, 0, 0]}
trajectory: {type: circle, radius: 0.2, period: 10}
controller: {type: saturated, model: paper, alpha: [11, 1.7, 6], beta: [40, 30, 30], K_c: [1, 2, 0.1], R_c: [0.4, 0.11, 0.5]}
output: {decimation: 1000001, snapshots: {width: 15, height: 8193}}
