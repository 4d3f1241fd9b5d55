<?xml version="1.0"?>
<!-- Bad: the root link cannot be left out. -->
<robot name="rootless">
  <link name="base_link"><collision><geometry><box size="0.6 0.4 0.2"/></geometry></collision></link>
  <planner>
    <max_curvature value="1"/>
    <ignore_link name="base_link"/>
  </planner>
</robot>
