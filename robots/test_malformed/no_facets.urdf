<?xml version="1.0"?>
<!-- A collision mesh that must be refused: meshes/no_facets.stl (line 8). -->
<robot name="no_facets">
  <link name="base">
    <collision>
      <origin xyz="0 0 0"/>
      <geometry>
        <mesh filename="meshes/no_facets.stl"/>
      </geometry>
    </collision>
  </link>
</robot>
