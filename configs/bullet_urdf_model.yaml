# The paper's controller with the rigid-body model of the URDF (composite rigid bodies, the
# same masses and inertias the Bullet multibody has) on the Bullet plant: plant and controller
# agree, up to Bullet's integration and the 1 kHz sampling, so what is left is the law's own
# tracking error on the physical chain.
name: bullet_urdf_model
duration: 30.0            # s
control_period: 1.0e-3    # s: the real PERA's 1 kHz
plant:
  type: bullet            # btMultiBody, double precision, RK4
  model: urdf
  urdf: assets/pera/pera.urdf
  physics_step: 1.0e-3    # s: one Bullet step per control period
  integrator: rk4
initial_state:
  q: [0.0, 0.0, 0.0]      # rad: arm hanging down
  q_dot: [0.0, 0.0, 0.0]  # rad/s
trajectory:
  type: circle
  radius: 0.2             # m
  period: 10.0            # s
controller:
  type: saturated         # Proposition 3
  model: urdf             # the rigid-body model of the same URDF: consistent with the plant
  urdf: assets/pera/pera.urdf
  alpha: [11.0, 1.7, 6.0] # N m: the paper's simulation gains
  beta: [40.0, 30.0, 30.0]  # 1/rad
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
# torque_limits: from the URDF's <limit effort> (18.77, 3.32, 7.72 N m); may only be lowered
metrics:
  settle_time: 10.0       # s: after the first period of the circle
output:
  dir: runs/bullet_urdf_model
