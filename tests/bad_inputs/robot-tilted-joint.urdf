<?xml version="1.0"?>
<!-- Bad: a box on a revolute joint about a tilted axis. -->
<robot name="tilted">
  <link name="base_link"><collision><geometry><box size="0.6 0.4 0.2"/></geometry></collision></link>
  <link name="arm"><collision><geometry><box size="0.6 0.4 0.2"/></geometry></collision></link>
  <joint name="arm_joint" type="revolute">
    <parent link="base_link"/>
    <child link="arm"/>
    <origin xyz="0.5 0 0"/>
    <axis xyz="0 1 1"/>
    <limit lower="-0.5" upper="0.5" effort="1" velocity="1"/>
  </joint>
  <planner><max_curvature value="1"/></planner>
</robot>
