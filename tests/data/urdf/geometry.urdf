<?xml version="1.0"?>
<!-- Geometry and inertial conventions: a mesh with origin and scale, the same mesh mirrored,
     primitives, an inertial frame rotated against the link frame, a continuous joint
     without limits. Meshes are the PERA's (paths relative to this file). -->
<robot name="geometry">
  <material name="red">
    <color rgba="1 0 0 1"/>
  </material>
  <link name="base"/>
  <joint name="spin" type="continuous">
    <parent link="base"/>
    <child link="body"/>
    <origin xyz="0.1 0 0" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 0 2"/>
  </joint>
  <link name="body">
    <inertial>
      <origin xyz="0.01 0.02 0.03" rpy="0.3 -0.2 0.5"/>
      <mass value="2.0"/>
      <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.015"/>
    </inertial>
    <visual>
      <origin xyz="0.1 -0.2 0.3" rpy="0.4 0.1 -0.7"/>
      <geometry>
        <mesh filename="package://pera/meshes/forearm.stl" scale="2 0.5 1.5"/>
      </geometry>
      <material name="red"/>
    </visual>
    <visual>
      <geometry>
        <mesh filename="package://pera/meshes/forearm.stl" scale="-1 1 1"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.5" rpy="0 0 0"/>
      <geometry>
        <box size="0.1 0.2 0.4"/>
      </geometry>
    </collision>
    <collision>
      <geometry>
        <cylinder radius="0.05" length="0.3"/>
      </geometry>
    </collision>
    <collision>
      <geometry>
        <sphere radius="0.07"/>
      </geometry>
    </collision>
  </link>
</robot>
