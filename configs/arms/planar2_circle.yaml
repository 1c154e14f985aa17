# The 2-joint planar arm (assets/arms/planar2.urdf) drawing a circle with its tool frame in its
# own plane (x-z), on Bullet, with the URDF's model and designed gains. Inverse kinematics turns
# the circle into joint angles before the run; the arm starts hanging down at rest and blends
# onto it. The side view looks across the arm's plane.
name: planar2_circle
duration: 20.0            # s
control_period: 1.0e-3    # s
plant:
  type: bullet
  urdf: assets/arms/planar2.urdf
initial_state:
  q: [0.0, 0.0]           # rad: hanging down, at rest
trajectory:
  type: cartesian_circle
  center: [0.3, 0.0, -0.35]  # m, in the arm's plane y = 0
  normal: [0.0, 1.0, 0.0]
  radius: 0.12            # m
  period: 8.0             # s
  posture: [0.6, -1.2]    # rad: where inverse kinematics starts (elbow bent one way)
  approach_duration: 3.0  # s
controller:
  type: saturated
  model: urdf
  urdf: assets/arms/planar2.urdf
  gains: auto
metrics:
  settle_time: 4.0        # s
output:
  dir: runs/planar2_circle
  snapshots:
    camera_side:
      direction: [0.0, -1.0, 0.0]  # across the arm's plane
