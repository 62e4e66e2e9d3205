<?xml version="1.0"?>
<!-- A collision mesh that must be refused: meshes/nan_vertex.stl (line 8). -->
<robot name="nan_mesh">
  <link name="base">
    <collision>
      <origin xyz="0 0 0"/>
      <geometry>
        <mesh filename="meshes/nan_vertex.stl"/>
      </geometry>
    </collision>
  </link>
</robot>
