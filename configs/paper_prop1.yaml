# The paper's unsaturated law (Proposition 1, phi(z) = K_I z) on the paper's model, starting at
# rest 0.05 rad off the desired trajectory on every joint.
name: paper_prop1
duration: 30.0
control_period: 1.0e-3
plant:
  type: model
  model: paper
  substep: 1.0e-3
initial_state:
  q_offset_from_desired: [0.05, 0.05, 0.05]  # rad: q0 = q_d(0) + offset
  q_dot: [0.0, 0.0, 0.0]                     # at rest (q_d_dot(0) is not zero)
trajectory:
  type: circle
  radius: 0.2
  period: 10.0
controller:
  type: unsaturated       # Proposition 1
  model: paper
  K_I: [100.0, 20.0, 40.0]
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
torque_limits: [18.77, 3.32, 7.72]
metrics:
  settle_time: 20.0
output:
  dir: runs/paper_prop1
