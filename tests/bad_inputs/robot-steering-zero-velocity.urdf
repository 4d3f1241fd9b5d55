<?xml version="1.0"?>
<!-- Bad: a declared speed derives the sharpness limit from the steering joint's velocity
     limit, which is zero. -->
<robot name="bad_steering_rate">
  <link name="base_link">
    <collision><geometry><box size="1.0 0.6 0.3"/></geometry></collision>
  </link>
  <link name="rear_wheel"/>
  <joint name="rear_wheel_joint" type="continuous">
    <parent link="base_link"/><child link="rear_wheel"/><axis xyz="0 1 0"/>
  </joint>
  <link name="knuckle"/>
  <joint name="steering_joint" type="revolute">
    <parent link="base_link"/><child link="knuckle"/>
    <origin xyz="0.8 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" effort="10" velocity="0"/>
  </joint>
  <link name="front_wheel"/>
  <joint name="front_wheel_joint" type="continuous">
    <parent link="knuckle"/><child link="front_wheel"/><axis xyz="0 1 0"/>
  </joint>
  <planner>
    <speed value="1.5"/>
  </planner>
</robot>
