<?xml version="1.0"?>
<!-- Bad: a negative max_curvature. -->
<robot name="bad_curvature">
  <link name="base_link">
    <collision><geometry><cylinder radius="0.3" length="0.2"/></geometry></collision>
  </link>
  <planner>
    <max_curvature value="-0.5"/>
  </planner>
</robot>
