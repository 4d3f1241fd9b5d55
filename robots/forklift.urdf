<?xml version="1.0"?>
<!-- A forklift-like robot for the heading-constrained suite (maps/suite/): a 1.4 x 0.8 m
     rectangle (forks raised and inside the outline) with a minimum turning radius of 2 m.

     A forklift steers with its rear wheels, so the point that moves along the path without
     side-slip is the middle of the fixed front (drive) axle: that is base_link. The body reaches
     0.4 m ahead of it (mast and forks) and 1.0 m behind (counterweight), so the footprint is
     x in [-1.0, 0.4] m, y in [-0.4, 0.4] m, and the tail swings out in turns.

     R_min = 2 m, kappa_max = 0.5 /m, given explicitly. The sharpness limit is kappa_max per
     metre, sigma_max = 0.5 1/m^2: from straight to full lock over no less than 1 m. -->
<robot name="forklift">
  <link name="base_link"/>

  <link name="body">
    <visual>
      <geometry>
        <box size="1.4 0.8 2.0"/>
      </geometry>
    </visual>
    <collision>
      <geometry>
        <box size="1.4 0.8 2.0"/>
      </geometry>
    </collision>
  </link>
  <joint name="body_joint" type="fixed">
    <parent link="base_link"/>
    <child link="body"/>
    <origin xyz="-0.3 0 1.0" rpy="0 0 0"/>
  </joint>

  <planner>
    <max_curvature value="0.5"/>
    <!-- 1/m^2: |dkappa/ds| <= 0.5, a full-lock transition takes at least 1 m. -->
    <max_sharpness value="0.5"/>
  </planner>
</robot>
