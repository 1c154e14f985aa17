duration: 2.0
plant: {type: model, model: paper}
initial_state: {q: [0.0, 0.0, 1.2]}
trajectory:
  type: cartesian_waypoints
  times: [0.0, 1.0]
  points: [[-0.44, 0.0, -0.5], [-0.4, 0.15, -0.35]]
controller: {type: computed_torque, model: paper, K_p: [100, 100, 100], K_d: [20, 20, 20]}
#--set trajectory.points=[[0, 0, 0]]
