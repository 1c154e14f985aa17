duration: 2.0
plant: {type: model, model: urdf, joint_limits: false}
initial_state:
  q: [0.0, 0.0, 0.0]
trajectory:
  type: cartesian_circle
  center: [-0.43634, 0.0, -0.32]
  normal: [-1.0, 0.0, 0.0]
  radius: 0.2
  period: 10.0
  start_angle: 0.5
  tool_frame: tool0
  posture: [0.0, 0.0, 1.2]
  approach_duration: 1.0
controller:
  type: pd_gravity
  model: urdf
  K_p: [100.0, 10.0, 40.0]
  K_d: [10.0, 1.0, 4.0]
#--set trajectory.radius=0.9
