<?xml version="1.0"?>
<!-- The moving link has no inertial: its dynamics would be undefined. -->
<robot name="no_inertial">
  <link name="base"/>
  <joint name="hinge" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="5" velocity="2"/>
  </joint>
  <link name="arm"/>
</robot>
