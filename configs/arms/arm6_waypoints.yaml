# The 6-joint arm through joint waypoints (a C2 spline, at rest at both ends), on Bullet, with
# the URDF's model and designed gains.
name: arm6_waypoints
duration: 10.0            # s
control_period: 1.0e-3    # s
plant:
  type: bullet
  urdf: assets/arms/arm6.urdf
initial_state:
  q: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]   # rad: upright, at rest
trajectory:
  type: waypoints
  times: [0.0, 2.0, 4.0, 6.0, 8.0]      # s
  q: [[0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
      [0.5, 0.6, 0.8, 0.5, 0.7, 0.4],
      [-0.4, 0.9, 0.4, -0.6, 1.0, -0.8],
      [0.2, 0.3, 1.1, 0.3, -0.5, 1.2],
      [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]]
controller:
  type: saturated
  model: urdf
  urdf: assets/arms/arm6.urdf
  gains: auto
metrics:
  settle_time: 0.0        # s: the spline starts where the arm is, at rest
output:
  dir: runs/arm6_waypoints
