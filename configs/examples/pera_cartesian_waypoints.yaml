# The PERA's tip through four points (a C2 Cartesian path, at rest at the first and the last),
# turned into joint angles by inverse kinematics before the run (docs/trajectories.md). The arm
# starts hanging down at rest and blends onto the path over 2 s; the path then holds its last
# point.
name: pera_cartesian_waypoints
duration: 12.0
plant:
  type: model
  model: paper
initial_state:
  q: [0.0, 0.0, 0.0]
trajectory:
  type: cartesian_waypoints
  times: [0.0, 3.0, 6.0, 8.0]      # s
  points: [[-0.44, 0.0, -0.5], [-0.4, 0.15, -0.35], [-0.3, -0.1, -0.3], [-0.45, 0.0, -0.45]]  # m
  posture: [0.0, 0.0, 1.2]          # rad: elbow bent
  approach_duration: 2.0
controller:
  type: saturated
  model: paper
  alpha: [11.0, 1.7, 6.0]
  beta: [40.0, 30.0, 30.0]
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
metrics:
  settle_time: 4.0
output:
  snapshots: false
  figures: false
