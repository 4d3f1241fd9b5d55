<?xml version="1.0"?>
<!-- Bad: the steering joint has a zero limit. -->
<robot name="steering_zero_limit">
  <link name="base_link"/>
  <link name="rear_wheel"/>
  <joint name="rear_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rear_wheel"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="knuckle"/>
  <joint name="steering_joint" type="revolute">
    <parent link="base_link"/>
    <child link="knuckle"/>
    <origin xyz="1.0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="0.0" effort="10" velocity="1"/>
  </joint>
  <link name="front_wheel"/>
  <joint name="front_wheel_joint" type="continuous">
    <parent link="knuckle"/>
    <child link="front_wheel"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
