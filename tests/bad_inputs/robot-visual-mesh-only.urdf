<?xml version="1.0"?>
<!-- Bad: only visual geometry, and it is a mesh. -->
<robot name="racecar">
  <link name="base_link">
    <visual><geometry><mesh filename="package://racecar/meshes/body.stl"/></geometry></visual>
  </link>
  <planner><max_curvature value="1"/></planner>
</robot>
