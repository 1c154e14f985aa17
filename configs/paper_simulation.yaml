# The seed paper's simulation section: the saturated law (Proposition 3) on the paper's own
# analytic model, tracking the end-effector circle. Plant and controller share the model, so
# this reproduces the paper's numbers exactly; errors are still falling at 30 s (joint 3's
# slow mode: 1 / (K_c3 R_c3) = 20 s).
name: paper_simulation
duration: 30.0            # s
control_period: 1.0e-3    # s: the real PERA's 1 kHz
plant:
  type: model             # integrate the model's equations of motion (RK4)
  model: paper
  substep: 1.0e-3         # s: largest RK4 step
initial_state:
  q: [0.0, 0.0, 0.0]      # rad: arm hanging down
  q_dot: [0.0, 0.0, 0.0]  # rad/s: p0 = 0
trajectory:
  type: circle
  radius: 0.2             # m
  period: 10.0            # s (the paper does not state it)
controller:
  type: saturated         # Proposition 3: alpha .* tanh(beta .* z)
  model: paper
  alpha: [11.0, 1.7, 6.0] # N m
  beta: [40.0, 30.0, 30.0]  # 1/rad
  K_c: [1.0, 2.0, 0.1]    # diagonal
  R_c: [0.4, 0.11, 0.5]   # diagonal
torque_limits: [18.77, 3.32, 7.72]  # N m: the PERA's motors
metrics:
  settle_time: 20.0       # s: the third period of the circle
output:
  dir: runs/paper_simulation
