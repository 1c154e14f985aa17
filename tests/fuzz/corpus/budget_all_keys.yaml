duration: 1.0e5
control_period: 1.0e-3
plant: {type: model, model: paper, substep: 1.0e-7}
initial_state: {q: [0, 0, 0]}
trajectory: {type: circle, radius: 0.2, period: 10}
controller: {type: saturated, model: paper, alpha: [11, 1.7, 6], beta: [40, 30, 30], K_c: [1, 2, 0.1], R_c: [0.4, 0.11, 0.5]}
output: {decimation: 100, snapshots: {every: 0.5}}
budget:
  max_ticks: 1.0e9
  max_plant_steps_per_tick: 1.0e5
  max_output_bytes: 1.0e12
  max_pictures: 1.0e6
