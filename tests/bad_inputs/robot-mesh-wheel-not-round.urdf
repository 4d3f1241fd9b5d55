<?xml version="1.0"?>
<!-- Bad: a 16-sided wheel mesh (radius 0.165 m) spins on its axle: its flats are 3.2 mm inside
     the circle it sweeps, more than the 1 mm a spinning shape may differ from its envelope. -->
<robot name="mesh_wheel_not_round">
  <link name="base_link"><collision><geometry><box size="0.6 0.4 0.2"/></geometry></collision></link>
  <link name="wheel">
    <collision>
      <origin rpy="1.5707963267948966 0 0"/>
      <geometry><mesh filename="../data/meshes/wheel-16.stl"/></geometry>
    </collision>
  </link>
  <joint name="wheel_joint" type="continuous">
    <parent link="base_link"/><child link="wheel"/><origin xyz="0 0.25 0"/><axis xyz="0 1 0"/>
  </joint>
  <planner><max_curvature value="1"/></planner>
</robot>
