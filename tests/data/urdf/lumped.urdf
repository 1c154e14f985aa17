<?xml version="1.0"?>
<!-- Fixed joints inside a chain: link b rides on link a (fixed), tool is massless, and the
     second moving joint starts from b, so body 0 is {a, b, tool} and joint 2's origin folds in
     the fixed joint. Link c's inertial frame is rotated: its tensor is not diagonal in the link
     axes, and c turns about two joint axes, so products of inertia matter. -->
<robot name="lumped">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="a"/>
    <origin xyz="0 0 0.1" rpy="0.2 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="4" velocity="5"/>
  </joint>
  <link name="a">
    <inertial>
      <origin xyz="0 0.01 -0.1" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0" iyy="0.012" iyz="0" izz="0.004"/>
    </inertial>
  </link>
  <joint name="a_to_b" type="fixed">
    <parent link="a"/>
    <child link="b"/>
    <origin xyz="0.05 0 -0.2" rpy="0 0.5 0.3"/>
  </joint>
  <link name="b">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0.1 0.2 0.3"/>
      <mass value="0.5"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="b_to_tool" type="fixed">
    <parent link="b"/>
    <child link="tool"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
  <joint name="j2" type="revolute">
    <parent link="b"/>
    <child link="c"/>
    <origin xyz="0 0.02 -0.1" rpy="0 0 0.4"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="2" velocity="5"/>
  </joint>
  <link name="c">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0.4 -0.3 0.2"/>
      <mass value="0.7"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.002"/>
    </inertial>
  </link>
</robot>
