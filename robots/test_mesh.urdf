<?xml version="1.0"?>
<!-- Mesh loading (tests/humanoid/test_loading.cpp): a path relative to this
     file with a per-axis scale, and a package:// path (package "robots" is this
     directory, found among the ancestors of the URDF's directory). -->
<robot name="test_mesh">
  <link name="base">
    <inertial><mass value="1"/><origin xyz="0 0 0"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><mesh filename="meshes/unit_cube.stl" scale="0.1 0.2 0.3"/></geometry>
    </collision>
  </link>
  <joint name="j" type="continuous">
    <parent link="base"/><child link="top"/>
    <origin xyz="0 0 0.5"/><axis xyz="0 0 1"/>
  </joint>
  <link name="top">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://robots/meshes/unit_cube.dae"/></geometry>
    </collision>
  </link>
</robot>
