<?xml version="1.0"?>
<!-- Bad: <planner> inside a <link> used to be ignored silently, leaving the robot unconstrained. -->
<robot name="misplaced">
  <link name="base_link">
    <collision><geometry><box size="0.6 0.4 0.2"/></geometry></collision>
    <planner><max_curvature value="1"/></planner>
  </link>
</robot>
