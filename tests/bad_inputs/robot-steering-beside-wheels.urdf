<?xml version="1.0"?>
<!-- Bad: steering joints level with the fixed wheels: no wheelbase. -->
<robot name="beside">
  <link name="base_link"><collision><geometry><box size="0.6 0.4 0.2"/></geometry></collision></link>
  <link name="rear_wheel"/>
  <joint name="rear_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rear_wheel"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="front_wheel"><collision><origin rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.1" length="0.05"/></geometry></collision></link>
  <joint name="steering_joint" type="revolute">
    <parent link="base_link"/>
    <child link="front_wheel"/>
    <origin xyz="0 0.2 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" effort="1" velocity="1"/>
  </joint>
</robot>
