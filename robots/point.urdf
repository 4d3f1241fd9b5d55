<?xml version="1.0"?>
<!-- The paper's robot (Chen et al. 2024): a point that follows curves of curvature at most
     1 /m. No geometry: <point/> says the footprint is a point; the limit is explicit. -->
<robot name="point">
  <link name="base_link"/>
  <planner>
    <point/>
    <max_curvature value="1.0"/>
  </planner>
</robot>
