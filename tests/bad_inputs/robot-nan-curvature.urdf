<?xml version="1.0"?>
<!-- Bad: a max_curvature that is not a number. -->
<robot name="bad_curvature">
  <link name="base_link">
    <collision><geometry><cylinder radius="0.3" length="0.2"/></geometry></collision>
  </link>
  <planner>
    <max_curvature value="fast"/>
  </planner>
</robot>
