<?xml version="1.0"?>
<!-- Bad: a mesh scale with two numbers. -->
<robot name="mesh_scale_bad">
  <link name="base_link">
    <collision><geometry><mesh filename="../data/meshes/box-ascii.stl" scale="1 1"/></geometry></collision>
  </link>
  <planner><max_curvature value="1"/></planner>
</robot>
