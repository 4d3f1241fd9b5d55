<?xml version="1.0"?>
<!-- Bad: a mesh scaled to nothing in y projects to a segment. -->
<robot name="mesh_zero_scale">
  <link name="base_link">
    <collision><geometry><mesh filename="../data/meshes/box-ascii.stl" scale="1 0 1"/></geometry></collision>
  </link>
  <planner><max_curvature value="1"/></planner>
</robot>
