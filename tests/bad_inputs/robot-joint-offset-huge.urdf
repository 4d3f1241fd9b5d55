<?xml version="1.0"?>
<!-- Bad: a sensor placed 1e308 m away; the error used to blame base_link. -->
<robot name="far">
  <link name="base_link"><collision><geometry><box size="0.6 0.4 0.2"/></geometry></collision></link>
  <link name="sensor"><collision><geometry><box size="0.6 0.4 0.2"/></geometry></collision></link>
  <joint name="far_joint" type="fixed">
    <parent link="base_link"/>
    <child link="sensor"/>
    <origin xyz="1e308 0 0"/>
  </joint>
  <planner><max_curvature value="1"/></planner>
</robot>
