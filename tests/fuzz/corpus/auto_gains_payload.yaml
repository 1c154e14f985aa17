duration: 1.0
plant:
  type: bullet
  mass_scale: [1.1, 0.9, 1.0]
  payload: {mass: 0.3, link: tool0, position: [0, 0, 0.02]}
initial_state: {q: [0, 0, 0]}
trajectory: {type: circle, radius: 0.2, period: 10, approach_duration: 0.5}
controller:
  type: saturated
  model: urdf
  gains: auto
  bandwidth: 40
#--set controller.alpha=[5, 1, 2]
