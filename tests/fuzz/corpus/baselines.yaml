duration: 1.0
plant: {type: model, model: urdf}
initial_state: {q: [0, 0, 0]}
trajectory: {type: circle, radius: 0.2, period: 10}
controller:
  type: pd_gravity_filtered
  model: paper
  K_p: [100, 50, 20]
  K_d: [10, 5, 0]
  velocity_cutoff: 50
#--set controller={type: computed_torque, model: urdf, K_p: [400, 400, 400], K_d: [40, 40, 40]}
