<?xml version="1.0"?>
<!-- The moving link's mass and inertia are positive but tiny (1e-20): a valid description,
     which MuJoCo's compiler refuses (moving bodies must be heavier than its mjMINVAL, 1e-15). -->
<robot name="tiny_mass">
  <link name="base"/>
  <joint name="hinge" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="5" velocity="2"/>
  </joint>
  <link name="arm"><inertial><mass value="1e-20"/><inertia ixx="1e-20" ixy="0" ixz="0" iyy="1e-20" iyz="0" izz="1e-20"/></inertial></link>
</robot>
