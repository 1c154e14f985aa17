# The bench's 6-joint arm (waist, shoulder, elbow, three-axis wrist) (assets/arms/arm6.urdf, made by tools/make_arm_urdf.py) on Bullet, blending
# from rest onto a fixed pose and holding it, with the URDF's model in the controller and
# designed gains (controller.gains: auto): nothing here was tuned for this arm.
name: arm6_hold
duration: 5.0             # s
control_period: 1.0e-3    # s
plant:
  type: bullet
  urdf: assets/arms/arm6.urdf
initial_state:
  q: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
trajectory:
  type: hold
  q: [0.5, 0.6, 0.8, 0.5, 0.7, 0.4]
  approach_duration: 2.0  # s: quintic blend from rest
controller:
  type: saturated
  model: urdf
  urdf: assets/arms/arm6.urdf
  gains: auto
metrics:
  settle_time: 3.0        # s
output:
  dir: runs/arm6_hold
