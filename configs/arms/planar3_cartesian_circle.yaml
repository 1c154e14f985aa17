# The 3-joint planar arm (assets/arms/planar3.urdf) drawing a circle with its tool frame in its
# own plane (x-z), on Bullet, with the URDF's model and designed gains. The arm moves its tool
# in x and z only, so the task names those axes (trajectory.task_axes): inverse kinematics
# solves them, y follows from the arm, and the third joint is redundant to the task: it keeps
# the posture in the null space. Without task_axes the task asks for three directions and is
# refused, naming the axes. The arm starts hanging down at rest and blends onto the circle.
name: planar3_cartesian_circle
duration: 20.0            # s
control_period: 1.0e-3    # s
plant:
  type: bullet
  urdf: assets/arms/planar3.urdf
initial_state:
  q: [0.0, 0.0, 0.0]      # rad: hanging down, at rest
trajectory:
  type: cartesian_circle
  center: [0.35, 0.0, -0.3]  # m, in the arm's plane y = 0
  normal: [0.0, 1.0, 0.0]
  radius: 0.12            # m
  period: 8.0             # s
  task_axes: [x, z]       # the arm's plane
  posture: [-0.3, -0.8, 0.4]  # rad: where inverse kinematics starts, kept in the null space
  approach_duration: 3.0  # s
controller:
  type: saturated
  model: urdf
  urdf: assets/arms/planar3.urdf
  gains: auto
metrics:
  settle_time: 4.0        # s
output:
  dir: runs/planar3_cartesian_circle
  snapshots:
    camera_side:
      direction: [0.0, -1.0, 0.0]  # across the arm's plane
