# The paper's controller with the URDF model on the Bullet plant (configs/bullet_urdf_model.yaml),
# 2 s (for sweep tests).
name: short_bullet
duration: 2.0
control_period: 1.0e-3
plant:
  type: bullet
  urdf: assets/pera/pera.urdf
initial_state:
  q: [0.0, 0.0, 0.0]
trajectory:
  type: circle
  radius: 0.2
  period: 10.0
controller:
  type: saturated
  model: urdf
  urdf: assets/pera/pera.urdf
  alpha: [11.0, 1.7, 6.0]
  beta: [40.0, 30.0, 30.0]
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
metrics:
  settle_time: 1.0
  certificate: off
output:
  snapshots: false
  figures: false
