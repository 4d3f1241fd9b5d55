<?xml version="1.0"?>
<!-- Bad: a lidar on a vertical revolute joint without <limit>: its swept outline is unknown. -->
<robot name="pan">
  <link name="base_link"><collision><geometry><box size="0.6 0.4 0.2"/></geometry></collision></link>
  <link name="lidar"><collision><geometry><box size="0.6 0.4 0.2"/></geometry></collision></link>
  <joint name="pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="lidar"/>
    <origin xyz="0.3 0 0.3"/>
    <axis xyz="0 0 1"/>
  </joint>
  <planner><max_curvature value="1"/></planner>
</robot>
