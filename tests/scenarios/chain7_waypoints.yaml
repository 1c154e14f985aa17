# The 7-joint reference chain (tests/data/urdf/chain7.urdf: a Panda-like arm, joints alternating
# z and y axes, efforts 87 N m on the first four and 12 N m on the wrist) through joint waypoints
# (a C2 spline, at rest at both ends) on Bullet, with the URDF's model and designed gains: what
# a new user's 7-joint arm asks of the bench (issue 17's figures: docs/torque_certificate.md and
# docs/benchmarks.md).
name: chain7_waypoints
duration: 6.0             # s
control_period: 1.0e-3    # s
plant:
  type: bullet
  urdf: tests/data/urdf/chain7.urdf
initial_state:
  q: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]   # rad: upright, at rest
trajectory:
  type: waypoints
  times: [0.0, 2.0, 4.0, 6.0]              # s
  q: [[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
      [0.3, 0.5, 0.2, -0.6, 0.1, 0.8, 0.0],
      [-0.4, 0.3, -0.3, -0.9, 0.4, 0.5, 0.6],
      [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]]
controller:
  type: saturated
  model: urdf
  urdf: tests/data/urdf/chain7.urdf
  gains: auto
metrics:
  settle_time: 0.0        # s: the spline starts where the arm is, at rest
output:
  dir: runs/chain7_waypoints
  snapshots: false
  figures: false
