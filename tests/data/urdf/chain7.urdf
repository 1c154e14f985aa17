<?xml version="1.0"?>
<!-- A 7-joint revolute chain for the certificate's stop tests (tests/cli/cli_certificate_stop_test.cpp,
     benchmarks/certificate_stop_latency.cpp): joints alternating z and y axes, link masses 3.5 to
     0.5 kg, lengths 0.1 to 0.3 m, efforts 87 N m on the first four and 12 N m on the wrist. Its
     torque certificate with the bounds takes a minute or more (its radii alone about a second):
     what those tests need, a long phase
     after the loop to be signalled in. Solid-rod inertias (m l^2 / 12 across, small along). -->
<robot name="chain7">
  <link name="base"/>
  <joint name="joint1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="87" velocity="2.5"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.02625" ixy="0" ixz="0" iyy="0.02625" iyz="0" izz="0.0028"/>
    </inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.7" upper="1.7" effort="87" velocity="2.5"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.0225" ixy="0" ixz="0" iyy="0.0225" iyz="0" izz="0.0024"/>
    </inertial>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="87" velocity="2.5"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.0130208" ixy="0" ixz="0" iyy="0.0130208" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="87" velocity="2.5"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.0104167" ixy="0" ixz="0" iyy="0.0104167" iyz="0" izz="0.0016"/>
    </inertial>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="12" velocity="2.5"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.0012"/>
    </inertial>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="12" velocity="2.5"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.001875" ixy="0" ixz="0" iyy="0.001875" iyz="0" izz="0.0008"/>
    </inertial>
  </link>
  <joint name="joint7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="12" velocity="2.5"/>
  </joint>
  <link name="link7">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000416667" ixy="0" ixz="0" iyy="0.000416667" iyz="0" izz="0.0004"/>
    </inertial>
  </link>
</robot>
