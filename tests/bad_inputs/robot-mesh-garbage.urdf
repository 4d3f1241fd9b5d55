<?xml version="1.0"?>
<!-- Bad: the collision mesh is a truncated ASCII STL (tests/data/meshes/garbage.stl). -->
<robot name="mesh_garbage">
  <link name="base_link">
    <collision><geometry><mesh filename="../data/meshes/garbage.stl"/></geometry></collision>
  </link>
  <planner><max_curvature value="1"/></planner>
</robot>
