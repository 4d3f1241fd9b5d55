<?xml version="1.0"?>
<!-- A small car-like robot with Ackermann steering.

     base_link is the centre of the rear axle (Nav2's convention for car-like robots), at wheel
     centre height. The chassis (1.2 x 0.6 m, centre 0.45 m ahead of the rear axle) and a lidar
     are welded to it by fixed joints, so the footprint is the chassis rectangle plus the lidar
     disc. The wheels are on continuous joints and stay inside the chassis outline (|y| <= 0.26).

     The <planner> element gives only the sharpness limit: the curvature limit is derived from
     the steering geometry.
     The steering joints are 0.9 m ahead of the rear wheels and turn at most 0.5 rad (the left
     one allows -0.55 rad, but the smaller bound counts), so
     kappa_max = tan(0.5) / 0.9 = 0.607 /m, R_min = 1.647 m.

     The frames are deliberately awkward, as in real files: the front axle frame is turned
     around (yaw = pi), the left steering joint has rpy="pi/2 0 0" with axis="0 1 0" (a vertical
     axis once composed, as in the gz_ros2_control Ackermann demo), and the rear wheels use the
     truncated rpy="-1.5707963 0 0". -->
<robot name="ackermann_car">
  <link name="base_link"/>

  <link name="chassis">
    <visual>
      <geometry>
        <box size="1.2 0.6 0.3"/>
      </geometry>
    </visual>
    <collision>
      <geometry>
        <box size="1.2 0.6 0.3"/>
      </geometry>
    </collision>
    <inertial>
      <mass value="40.0"/>
      <inertia ixx="1.5" ixy="0" ixz="0" iyy="5.1" iyz="0" izz="6.0"/>
    </inertial>
  </link>
  <joint name="chassis_joint" type="fixed">
    <parent link="base_link"/>
    <child link="chassis"/>
    <origin xyz="0.45 0 0.2" rpy="0 0 0"/>
  </joint>

  <link name="lidar">
    <collision>
      <geometry>
        <cylinder radius="0.05" length="0.07"/>
      </geometry>
    </collision>
  </link>
  <joint name="lidar_joint" type="fixed">
    <parent link="chassis"/>
    <child link="lidar"/>
    <origin xyz="0.35 0 0.185"/>
  </joint>

  <!-- Rear axle: wheel centres at x = 0 in base_link. -->
  <link name="rear_left_wheel">
    <collision>
      <geometry>
        <cylinder radius="0.15" length="0.08"/>
      </geometry>
    </collision>
  </link>
  <joint name="rear_left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rear_left_wheel"/>
    <origin xyz="0 0.22 0" rpy="-1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="rear_right_wheel">
    <collision>
      <geometry>
        <cylinder radius="0.15" length="0.08"/>
      </geometry>
    </collision>
  </link>
  <joint name="rear_right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rear_right_wheel"/>
    <origin xyz="0 -0.22 0" rpy="-1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <!-- Front axle frame at x = 0.9, turned around: its +y points to the robot's right. -->
  <link name="front_axle"/>
  <joint name="front_axle_joint" type="fixed">
    <parent link="base_link"/>
    <child link="front_axle"/>
    <origin xyz="0.9 0 0" rpy="0 0 3.141592653589793"/>
  </joint>

  <link name="front_left_knuckle"/>
  <joint name="front_left_steering_joint" type="revolute">
    <parent link="front_axle"/>
    <child link="front_left_knuckle"/>
    <origin xyz="0 -0.22 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.55" upper="0.5" effort="20" velocity="1.0"/>
  </joint>
  <link name="front_left_wheel">
    <collision>
      <geometry>
        <cylinder radius="0.15" length="0.08"/>
      </geometry>
    </collision>
  </link>
  <joint name="front_left_wheel_joint" type="continuous">
    <parent link="front_left_knuckle"/>
    <child link="front_left_wheel"/>
    <axis xyz="0 0 1"/>
  </joint>

  <link name="front_right_knuckle"/>
  <joint name="front_right_steering_joint" type="revolute">
    <parent link="front_axle"/>
    <child link="front_right_knuckle"/>
    <origin xyz="0 0.22 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.5" upper="0.5" effort="20" velocity="1.0"/>
  </joint>
  <link name="front_right_wheel">
    <collision>
      <geometry>
        <cylinder radius="0.15" length="0.08"/>
      </geometry>
    </collision>
  </link>
  <joint name="front_right_wheel_joint" type="continuous">
    <parent link="front_right_knuckle"/>
    <child link="front_right_wheel"/>
    <origin rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <!-- Sharpness limit sigma_max = 0.607 1/m^2, numerically kappa_max per metre: the curvature
       may go from straight to full lock (kappa_max = 0.607 /m) over no less than 1 m of
       driving, so the front wheels never have to turn at once. (It could also be derived from
       the steering joints' velocity limit, 1.0 rad/s, with a <speed value=".."/> in m/s:
       sigma = 1.0 / (0.9 * v).) -->
  <planner>
    <max_sharpness value="0.607"/>
  </planner>

  <!-- Simulator extension blocks are ignored by slimepath (and dropped by urdf-rs). -->
  <gazebo>
    <plugin filename="gz-sim-ackermann-steering-system" name="gz::sim::systems::AckermannSteering">
      <wheel_base>0.9</wheel_base>
      <steering_limit>0.5</steering_limit>
    </plugin>
  </gazebo>
</robot>
