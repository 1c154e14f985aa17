# The 2-joint planar arm through joint waypoints (a C2 spline, at rest at both ends), on Bullet,
# with the URDF's model and designed gains.
name: planar2_waypoints
duration: 10.0            # s
control_period: 1.0e-3    # s
plant:
  type: bullet
  urdf: assets/arms/planar2.urdf
initial_state:
  q: [0.0, 0.0]           # rad: hanging down, at rest
trajectory:
  type: waypoints
  times: [0.0, 2.0, 4.0, 6.0, 8.0]      # s
  q: [[0.0, 0.0], [0.8, -0.6], [1.2, -1.4], [0.4, -0.8], [0.0, 0.0]]
controller:
  type: saturated
  model: urdf
  urdf: assets/arms/planar2.urdf
  gains: auto
metrics:
  settle_time: 0.0        # s: the spline starts where the arm is, at rest
output:
  dir: runs/planar2_waypoints
  snapshots:
    camera_side:
      direction: [0.0, -1.0, 0.0]  # across the arm's plane
