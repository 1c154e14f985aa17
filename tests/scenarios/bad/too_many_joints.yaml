# expect: the robot has 8 moving joints, at most 7 are supported
# Vectors of the robot's 8 entries: the robot's joint count is the error, not their length.
duration: 0.2
plant:
  type: bullet
  urdf: ../../data/urdf/chain8.urdf
initial_state:
  q: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
trajectory:
  type: hold
  q: [0.3, 0.5, 0.2, -0.6, 0.1, 0.8, 0.0, 0.0]
controller:
  type: saturated
  model: urdf
  urdf: ../../data/urdf/chain8.urdf
  gains: auto
