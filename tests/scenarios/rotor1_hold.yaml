# One link turning about the vertical (tests/data/urdf/rotor1.urdf) holding an angle on Bullet
# with designed gains and viscous friction: a loop with no coupling and no gravity, whose coupled
# figure equals the per-joint one (tests/scenario/coupled_loop_test.cpp, with sensor delays set
# by overrides).
name: rotor1_hold
duration: 5.0             # s: the hold has long converged to its fixed point by then
control_period: 1.0e-3    # s
plant:
  type: bullet
  urdf: tests/data/urdf/rotor1.urdf
  friction:
    viscous: [0.02]       # N m s/rad
initial_state:
  q: [0.0]
trajectory:
  type: hold
  q: [0.4]
controller:
  type: saturated
  model: urdf
  urdf: tests/data/urdf/rotor1.urdf
  gains: auto
metrics:
  settle_time: 3.0        # s: the step from 0 to 0.4 rad has died out by then
output:
  dir: runs/rotor1_hold
  snapshots: false
  figures: false
