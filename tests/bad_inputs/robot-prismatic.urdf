<?xml version="1.0"?>
<!-- Bad: a fork on a prismatic joint: its outline moves. -->
<robot name="forklift">
  <link name="base_link"><collision><geometry><box size="0.6 0.4 0.2"/></geometry></collision></link>
  <link name="fork"><collision><geometry><box size="0.6 0.4 0.2"/></geometry></collision></link>
  <joint name="lift_joint" type="prismatic">
    <parent link="base_link"/>
    <child link="fork"/>
    <origin xyz="0.5 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.5" effort="1" velocity="1"/>
  </joint>
  <planner><max_curvature value="1"/></planner>
</robot>
