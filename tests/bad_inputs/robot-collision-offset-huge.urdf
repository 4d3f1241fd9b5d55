<?xml version="1.0"?>
<!-- Bad: a collision shape placed 1e300 m away inside its link. -->
<robot name="far_collision">
  <link name="base_link">
    <collision><origin xyz="0 1e300 0"/><geometry><box size="0.6 0.4 0.2"/></geometry></collision>
  </link>
  <planner><max_curvature value="1"/></planner>
</robot>
