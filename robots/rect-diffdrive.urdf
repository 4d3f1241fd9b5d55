<?xml version="1.0"?>
<!-- A rectangular differential-drive warehouse robot: a 0.6 x 0.4 m chassis on base_link (the
     midpoint of the drive axle), two drive wheels in wheel wells and a caster ball at the back.

     Footprint: the chassis box plus the caster (fixed to base_link), i.e. a 0.6 x 0.4 m
     rectangle; the caster sphere lies inside it. The wheels are on continuous joints and are not
     part of the footprint; they sit inside the chassis outline (|y| <= 0.19 < 0.2).

     Curvature: a diff drive can turn on the spot, but with a payload on top a warehouse AGV
     is run on arcs of at least 1 m radius so loads do not shift and the path can be tracked at
     speed, hence an explicit 1 /m. -->
<robot name="rect_diffdrive">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.1"/>
      <mass value="25.0"/>
      <inertia ixx="0.4" ixy="0" ixz="0" iyy="0.8" iyz="0" izz="1.1"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1"/>
      <geometry>
        <box size="0.6 0.4 0.2"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.1"/>
      <geometry>
        <box size="0.6 0.4 0.2"/>
      </geometry>
    </collision>
  </link>

  <link name="left_wheel">
    <collision>
      <geometry>
        <cylinder radius="0.08" length="0.04"/>
      </geometry>
    </collision>
  </link>
  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.17 0.08" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <link name="right_wheel">
    <collision>
      <geometry>
        <cylinder radius="0.08" length="0.04"/>
      </geometry>
    </collision>
  </link>
  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.17 0.08" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <link name="caster">
    <collision>
      <geometry>
        <sphere radius="0.04"/>
      </geometry>
    </collision>
  </link>
  <joint name="caster_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster"/>
    <origin xyz="-0.24 0 0.04"/>
  </joint>

  <planner>
    <max_curvature value="1.0"/>
  </planner>
</robot>
