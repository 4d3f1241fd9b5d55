<?xml version="1.0"?>
<!-- Bad: a binary STL whose third vertex has x = NaN (tests/data/meshes/nan.stl). -->
<robot name="mesh_nan">
  <link name="base_link">
    <collision><geometry><mesh filename="../data/meshes/nan.stl"/></geometry></collision>
  </link>
  <planner><max_curvature value="1"/></planner>
</robot>
