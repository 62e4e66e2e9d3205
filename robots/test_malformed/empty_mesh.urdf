<?xml version="1.0"?>
<!-- A collision mesh that must be refused: meshes/empty.stl (line 8). -->
<robot name="empty_mesh">
  <link name="base">
    <collision>
      <origin xyz="0 0 0"/>
      <geometry>
        <mesh filename="meshes/empty.stl"/>
      </geometry>
    </collision>
  </link>
</robot>
