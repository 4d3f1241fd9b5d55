<?xml version="1.0"?>
<!-- Bad: package:// with a package name but no file in it. -->
<robot name="mesh_package_without_path">
  <link name="base_link">
    <collision><geometry><mesh filename="package://demo_car"/></geometry></collision>
  </link>
  <planner><max_curvature value="1"/></planner>
</robot>
