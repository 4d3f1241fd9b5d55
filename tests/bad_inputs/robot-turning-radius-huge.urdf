<?xml version="1.0"?>
<!-- Bad: a turning radius of 1e200 m (κ = 1e-200) once reached parry as a negative AABB loosening and panicked. -->
<robot name="huge_radius">
  <link name="base_link"><collision><geometry><box size="0.6 0.4 0.2"/></geometry></collision></link>
  <planner>
    <min_turning_radius value="1e200"/>
  </planner>
</robot>
