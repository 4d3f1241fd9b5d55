<?xml version="1.0"?>
<!-- Bad: a mesh behind an http:// URL, which is never fetched. -->
<robot name="mesh_http">
  <link name="base_link">
    <collision><geometry><mesh filename="http://example.com/meshes/body.stl"/></geometry></collision>
  </link>
  <planner><max_curvature value="1"/></planner>
</robot>
