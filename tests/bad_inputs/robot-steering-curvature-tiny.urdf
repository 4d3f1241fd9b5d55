<?xml version="1.0"?>
<!-- Bad: a steering limit of 1e-9 rad gives κ = 2e-9 /m, below the supported range. -->
<robot name="stiff">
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
    <origin xyz="0.5 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1e-9" upper="1e-9" effort="1" velocity="1"/>
  </joint>
</robot>
