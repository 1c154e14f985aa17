# expect: bad/cartesian_circle_out_of_reach.yaml:9:3: trajectory: cartesian_circle: out of reach at 0.0 deg on the circle (t = 0 s): inverse kinematics stays 0.22 m from the point [-0.44, 0, -0.92]
duration: 1.0
plant:
  type: model
  model: paper
initial_state:
  q: [0.0, 0.0, 0.0]
trajectory:
  type: cartesian_circle
  center: [-0.44, 0.0, -0.32]
  normal: [-1, 0, 0]
  radius: 0.6
  period: 10.0
  posture: [0.0, 0.0, 1.2]
controller:
  type: saturated
  model: paper
  alpha: [11.0, 1.7, 6.0]
  beta: [40.0, 30.0, 30.0]
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
