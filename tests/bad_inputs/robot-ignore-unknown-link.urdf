<?xml version="1.0"?>
<!-- Bad: <ignore_link> names a link the robot does not have. -->
<robot name="typo">
  <link name="base_link"><collision><geometry><box size="0.6 0.4 0.2"/></geometry></collision></link>
  <planner>
    <max_curvature value="1"/>
    <ignore_link name="top_plate"/>
  </planner>
</robot>
