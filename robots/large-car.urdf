<?xml version="1.0"?>
<!-- A larger car-like robot for the heading-constrained suite (maps/suite/): a 2.0 x 1.0 m body
     and a minimum turning radius of 2.5 m.

     base_link is the centre of the rear axle (Nav2's convention for car-like robots). The body
     box is 0.7 m ahead of it (0.3 m rear overhang, 1.7 m from the rear axle to the nose), so the
     footprint is x in [-0.3, 1.7] m, y in [-0.5, 0.5] m. The wheels sit inside that outline and
     have no collision geometry of their own, so the footprint is the one rectangle.

     The turning radius is given explicitly, not derived from steering joints:
     R_min = 2.5 m, kappa_max = 0.4 /m.

     The sharpness limit is kappa_max per metre, sigma_max = 0.4 1/m^2: from straight to full
     lock over no less than 1 m of driving. -->
<robot name="large_car">
  <link name="base_link"/>

  <link name="body">
    <visual>
      <geometry>
        <box size="2.0 1.0 0.6"/>
      </geometry>
    </visual>
    <collision>
      <geometry>
        <box size="2.0 1.0 0.6"/>
      </geometry>
    </collision>
  </link>
  <joint name="body_joint" type="fixed">
    <parent link="base_link"/>
    <child link="body"/>
    <origin xyz="0.7 0 0.4" rpy="0 0 0"/>
  </joint>

  <planner>
    <min_turning_radius value="2.5"/>
    <!-- 1/m^2: |dkappa/ds| <= 0.4, a full-lock transition takes at least 1 m. -->
    <max_sharpness value="0.4"/>
  </planner>
</robot>
