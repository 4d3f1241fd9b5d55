<?xml version="1.0"?>
<!-- Bad: the collision "mesh" is a Markdown file: neither STL, OBJ nor COLLADA. -->
<robot name="mesh_unknown_format">
  <link name="base_link">
    <collision><geometry><mesh filename="../data/SOURCES.md"/></geometry></collision>
  </link>
  <planner><max_curvature value="1"/></planner>
</robot>
