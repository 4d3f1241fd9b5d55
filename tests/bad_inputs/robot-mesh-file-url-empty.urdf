<?xml version="1.0"?>
<!-- Bad: file:// without a path. -->
<robot name="mesh_file_url_empty">
  <link name="base_link">
    <collision><geometry><mesh filename="file://"/></geometry></collision>
  </link>
  <planner><max_curvature value="1"/></planner>
</robot>
