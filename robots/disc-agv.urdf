<?xml version="1.0"?>
<!-- A round AGV, 0.6 m across. Its collision cylinder is vertical, so the footprint is a disc
     of radius 0.3 m centred on base_link. It is differential drive and could turn on the
     spot, but slimepath plans curvature-limited paths, so a limit is given explicitly:
     2 /m (R_min = 0.5 m), gentle enough to follow at cruising speed. -->
<robot name="disc_agv">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.3" length="0.25"/>
      </geometry>
    </collision>
  </link>
  <planner>
    <max_curvature value="2.0"/>
  </planner>
</robot>
