# expect: bad/circle_on_other_robot.yaml:10:9: trajectory.type: 'circle' is the PERA's joint-space circle (joints shoulder_pitch, shoulder_yaw, elbow_pitch); this robot's joints are base_yaw, shoulder, elbow, wrist: use type cartesian_circle (a circle of the tool frame for any arm)
duration: 1.0
plant:
  type: model
  model: urdf
  urdf: tests/data/urdf/four_joint_arm.urdf
initial_state:
  q: [0.0, 0.0, 0.0, 0.0]
trajectory:
  type: circle
  radius: 0.1
  period: 10.0
controller:
  type: saturated
  model: urdf
  urdf: tests/data/urdf/four_joint_arm.urdf
  alpha: [11.0, 11.0, 6.0, 2.0]
  beta: [40.0, 30.0, 30.0, 30.0]
  K_c: [1.0, 2.0, 0.1, 0.1]
  R_c: [0.4, 0.11, 0.5, 0.5]
