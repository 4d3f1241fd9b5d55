<?xml version="1.0"?>
<!-- Bad: the root link's only collision geometry is a mesh behind a package:// URL. -->
<robot name="mesh_only">
  <link name="base_link">
    <collision>
      <geometry>
        <mesh filename="package://demo_car/meshes/body.stl" scale="1 1 1"/>
      </geometry>
    </collision>
  </link>
</robot>
