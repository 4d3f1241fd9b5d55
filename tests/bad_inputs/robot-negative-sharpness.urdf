<?xml version="1.0"?>
<!-- Bad: a negative max_sharpness (1/m²). -->
<robot name="bad_sharpness">
  <link name="base_link">
    <collision><geometry><cylinder radius="0.3" length="0.2"/></geometry></collision>
  </link>
  <planner>
    <max_sharpness value="-0.5"/>
  </planner>
</robot>
