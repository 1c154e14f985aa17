# The 6-joint arm (assets/arms/arm6.urdf) drawing a circle with its tool frame in a vertical
# plane in front of it, on Bullet, with the URDF's model and designed gains. Position only: the
# arm is redundant (6 joints, 3 coordinates), so inverse kinematics keeps the posture below in
# its null space. The arm starts upright at rest and blends onto the circle.
name: arm6_circle
duration: 20.0            # s
control_period: 1.0e-3    # s
plant:
  type: bullet
  urdf: assets/arms/arm6.urdf
initial_state:
  q: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]   # rad: upright, at rest
trajectory:
  type: cartesian_circle
  center: [0.4, 0.0, 0.8]   # m
  normal: [1.0, 0.0, 0.0]   # the plane x = 0.4, facing the arm
  radius: 0.1               # m
  period: 8.0               # s
  posture: [0.0, 0.7, 0.9, 0.0, 0.5, 0.0]   # rad: shoulder forward, elbow and wrist bent
  approach_duration: 3.0    # s
controller:
  type: saturated
  model: urdf
  urdf: assets/arms/arm6.urdf
  gains: auto
metrics:
  settle_time: 4.0          # s
output:
  dir: runs/arm6_circle
