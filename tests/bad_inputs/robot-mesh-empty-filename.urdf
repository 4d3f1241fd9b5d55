<?xml version="1.0"?>
<!-- Bad: an empty mesh filename. -->
<robot name="mesh_empty_filename">
  <link name="base_link">
    <collision><geometry><mesh filename=""/></geometry></collision>
  </link>
  <planner><max_curvature value="1"/></planner>
</robot>
