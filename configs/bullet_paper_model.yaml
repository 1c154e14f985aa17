# The paper's controller, with the paper's analytic model, on the physical arm: a Bullet
# multibody built from assets/pera/pera.urdf and its meshes. The model mismatch is real (the
# paper's M(q) is not the mass matrix of any rigid chain, docs/pera_models.md), as on the paper's robot:
# the errors are those of the paper's experiment without friction, not of its simulation.
name: bullet_paper_model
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
  model: paper            # the paper's analytic model (mismatched with the plant)
  alpha: [11.0, 1.7, 6.0] # N m: the paper's simulation gains
  beta: [40.0, 30.0, 30.0]  # 1/rad
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
# torque_limits: from the URDF's <limit effort> (18.77, 3.32, 7.72 N m); may only be lowered
metrics:
  settle_time: 10.0       # s: after the first period of the circle
output:
  dir: runs/bullet_paper_model
