<?xml version="1.0"?>
<!-- A 4-joint arm (yaw, then three pitch joints), redundant for the tool position: for the
     cartesian_circle tests (inverse kinematics with a posture in the null space). Joint names
     are not the PERA's. -->
<robot name="four_joint_arm">
  <link name="base"/>
  <joint name="base_yaw" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="40" velocity="5"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.12" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.005"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="40" velocity="5"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0 0 0.17" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.005"/>
    </inertial>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0 0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="20" velocity="5"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.0025"/>
    </inertial>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="6" velocity="5"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.00025"/>
    </inertial>
  </link>
  <joint name="flange_joint" type="fixed">
    <parent link="link4"/>
    <child link="flange"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
  <link name="flange"/>
</robot>
