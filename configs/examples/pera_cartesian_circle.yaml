# Roughly the paper's circle, as a Cartesian circle of the PERA's tip: r = 0.2 m, T = 10 s, in the
# vertical plane x = -0.44 m (the tip's x at q = [0, 0, pi/2 - asin(r / L2)], L2 cos A), centred
# at the elbow's height, starting at its bottom point and turning like the paper's (normal -x).
# Inverse kinematics turns it into joint angles before the run (docs/trajectories.md); the arm
# starts hanging down at rest and blends onto it over 5 s, as in the paper's experiment.
name: pera_cartesian_circle
duration: 30.0
plant:
  type: model
  model: paper
initial_state:
  q: [0.0, 0.0, 0.0]
trajectory:
  type: cartesian_circle
  center: [-0.43634, 0.0, -0.32]   # m: (-L2 cos A, 0, -L1), A = asin(0.2 / 0.48)
  normal: [-1.0, 0.0, 0.0]
  radius: 0.2
  period: 10.0
  posture: [0.0, 0.0, 1.2]          # rad: elbow bent, as the paper's circle
  approach_duration: 5.0
controller:
  type: saturated
  model: paper
  alpha: [11.0, 1.7, 6.0]
  beta: [40.0, 30.0, 30.0]
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
metrics:
  settle_time: 20.0
output:
  snapshots: false
  figures: false
