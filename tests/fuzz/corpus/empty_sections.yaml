duration: 1.0
plant: {}
initial_state:
trajectory: []
controller: null
metrics: {}
output: {}
