<?xml version="1.0"?>
<!-- A collision mesh that must be refused: meshes/no_such_mesh.stl (line 8). -->
<robot name="missing_mesh">
  <link name="base">
    <collision>
      <origin xyz="0 0 0"/>
      <geometry>
        <mesh filename="meshes/no_such_mesh.stl"/>
      </geometry>
    </collision>
  </link>
</robot>
