<?xml version="1.0"?>
<!-- One link turning about the vertical axis (gravity along -z does no work on it): the whole
     arm's closed loop is exactly one joint's, with no coupling and no gravity stiffness, so the
     coupled loop's figure must equal the per-joint analysis's (tests/scenario/coupled_loop_test.cpp).
     A 1 kg rod whose centre of mass is 0.2 m from the axis: M = izz + m r^2 = 0.05 + 0.04 = 0.09
     kg m^2. -->
<robot name="rotor1">
  <link name="base"/>
  <joint name="turn" type="revolute">
    <parent link="base"/>
    <child link="rod"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="5" velocity="5"/>
  </joint>
  <link name="rod">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.05"/>
    </inertial>
  </link>
</robot>
