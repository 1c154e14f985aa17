# The physical arm of the paper's experiment (friction, 16-bit encoders, a 5 s blend from rest
# onto the circle), with gains nobody tuned: `gains: auto` designs them from the controller's
# model along this trajectory, the motor limits and the 1 kHz period (a critically damped joint
# loop at 50 rad/s, alpha half the torque the trajectory leaves; docs/starting_gains.md).
# `pera check` prints the gains it chose.
name: bullet_auto_gains
duration: 30.0            # s
control_period: 1.0e-3    # s: 1 kHz
plant:
  type: bullet
  model: urdf
  urdf: assets/pera/pera.urdf
  physics_step: 1.0e-3    # s
  integrator: rk4
  friction:
    viscous: [0.1, 0.1, 0.1]       # N m s/rad
    coulomb: [0.05, 0.05, 0.05]    # N m
    coulomb_velocity: 0.05         # rad/s
  sensors:
    counts_per_revolution: 65536   # 16-bit encoders
initial_state:
  q: [0.0, 0.0, 0.0]      # rad: hanging down, at rest
trajectory:
  type: circle
  radius: 0.2             # m
  period: 10.0            # s
  approach_duration: 5.0  # s
controller:
  type: saturated
  model: urdf             # the URDF's rigid-body model
  urdf: assets/pera/pera.urdf
  gains: auto             # bandwidth: 0.05 / control_period = 50 rad/s unless given
metrics:
  settle_time: 10.0       # s
output:
  dir: runs/bullet_auto_gains
