<?xml version="1.0"?>
<!-- Bad: xacro source, not expanded URDF. -->
<robot name="car" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="length" value="1.2"/>
  <link name="base_link">
    <collision>
      <geometry>
        <box size="${length} 0.6 0.3"/>
      </geometry>
    </collision>
  </link>
</robot>
