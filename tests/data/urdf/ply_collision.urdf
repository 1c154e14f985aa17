<?xml version="1.0"?>
<!-- A pendulum whose collision mesh is a PLY file: assimp (the description, Bullet's colliders,
     the renderer) reads it, MuJoCo 2.2.2 does not ("Unknown mesh file type"). -->
<robot name="ply_collision">
  <link name="base"/>
  <joint name="hinge" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="5" velocity="2"/>
  </joint>
  <link name="arm">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <collision>
      <geometry>
        <mesh filename="meshes/tetra.ply"/>
      </geometry>
    </collision>
  </link>
</robot>
