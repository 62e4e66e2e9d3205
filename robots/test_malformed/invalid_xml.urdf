<?xml version="1.0"?>
<!-- Not well-formed XML: the <link> of line 4 is closed by </joint> on line 6. -->
<robot name="invalid_xml">
  <link name="base">
    <inertial><mass value="1"/></inertial>
  </joint>
</robot>
