<?xml version="1.0"?>
<!-- Bad: a box on a continuous joint about y: its outline changes as it turns. -->
<robot name="paddle">
  <link name="base_link"><collision><geometry><box size="0.6 0.4 0.2"/></geometry></collision></link>
  <link name="paddle"><collision><geometry><box size="0.6 0.4 0.2"/></geometry></collision></link>
  <joint name="paddle_joint" type="continuous">
    <parent link="base_link"/>
    <child link="paddle"/>
    <origin xyz="0.5 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <planner><max_curvature value="1"/></planner>
</robot>
