duration: 100.0
plant: {type: model, model: paper}
initial_state: {q: [0, 0, 0]}
trajectory: {type: circle, radius: 0.2, period: 10}
controller: {type: saturated, model: paper, alpha: [11, 1.7, 6], beta: [40, 30, 30], K_c: [1, 2, 0.1], R_c: [0.4, 0.11, 0.5]}
output: {snapshots: {every: 0.01}}
budget: {max_ticks: 1.0e4, max_plant_steps_per_tick: 0, max_output_bytes: 1e16, max_pictures: -1}
#--set budget.max_ticks=1e13
#--set budget.max_pictures=10
