<?xml version="1.0"?>
<!-- Bad: a wheel's collision mesh names a file, relative to this URDF, that does not exist. -->
<robot name="mesh_missing">
  <link name="base_link"><collision><geometry><box size="0.6 0.4 0.2"/></geometry></collision></link>
  <link name="wheel">
    <collision><geometry><mesh filename="meshes/no-such-wheel.stl"/></geometry></collision>
  </link>
  <joint name="wheel_joint" type="continuous">
    <parent link="base_link"/><child link="wheel"/><origin xyz="0 0.25 0"/><axis xyz="0 1 0"/>
  </joint>
  <planner><max_curvature value="1"/></planner>
</robot>
