# The paper's experiment, on the simulated physical arm: start at rest hanging down, blend
# smoothly onto the circle, track it with the experiment's gains exactly as the paper prints
# them. R_c is small on joints 1 and 2 (1e-4, 1e-5: x_c nearly frozen there), so the loop has
# little damping of its own and relies on the joints' friction, as the real PERA does: without
# friction joint 2 swings by ~0.75 rad, with the viscous friction below it tracks
# (docs/pera_models.md, "Reference figures"). The encoders quantize.
name: bullet_experiment
duration: 30.0            # s
control_period: 1.0e-3    # s: 1 kHz
plant:
  type: bullet
  model: urdf
  urdf: assets/pera/pera.urdf
  physics_step: 1.0e-3    # s
  integrator: rk4
  friction:               # joint torques added by the plant at every physics step
    viscous: [0.1, 0.1, 0.1]       # N m s/rad: enough to damp the experiment gains
    coulomb: [0.05, 0.05, 0.05]    # N m
    coulomb_velocity: 0.05         # rad/s: tanh width; keeps F_c / (v_s M22) * h < 0.2
  sensors:
    counts_per_revolution: 65536   # 16-bit encoders: 9.6e-5 rad
initial_state:
  q: [0.0, 0.0, 0.0]      # rad: hanging down, at rest
  q_dot: [0.0, 0.0, 0.0]
trajectory:
  type: circle
  radius: 0.2             # m
  period: 10.0            # s
  approach_duration: 5.0  # s: quintic blend from q0 onto the circle
controller:
  type: saturated
  model: paper            # as on the real robot: the paper's model, not the plant's
  # The paper's experiment gains, as printed: R_c = diag(1, 0.1, 4500) x 1e-4.
  alpha: [11.0, 2.0, 6.0]       # N m
  beta: [400.0, 100.0, 120.0]   # 1/rad
  K_c: [30.0, 20.0, 200.0]
  R_c: [1.0e-4, 1.0e-5, 0.45]
metrics:
  settle_time: 10.0       # s
output:
  dir: runs/bullet_experiment
