<?xml version="1.0"?>
<!-- Bad: no collision or visual geometry and no <planner><point/>: the footprint is unknown. -->
<robot name="nothing">
  <link name="base_link"/>
  <planner><max_curvature value="1"/></planner>
</robot>
