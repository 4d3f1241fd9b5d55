<?xml version="1.0"?>
<!-- Bad: κ = 1e9 /m, a turning radius of a nanometre. -->
<robot name="huge_curvature">
  <link name="base_link"><collision><geometry><box size="0.6 0.4 0.2"/></geometry></collision></link>
  <planner>
    <max_curvature value="1e9"/>
  </planner>
</robot>
