<?xml version="1.0"?>
<!-- Bad: the <link> element is closed with the wrong tag on line 6. -->
<robot name="malformed">
  <link name="base_link">
    <collision>
  </link>
</robot>
