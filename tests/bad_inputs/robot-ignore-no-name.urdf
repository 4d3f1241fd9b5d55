<?xml version="1.0"?>
<!-- Bad: <ignore_link> without a name. -->
<robot name="anonymous">
  <link name="base_link"><collision><geometry><box size="0.6 0.4 0.2"/></geometry></collision></link>
  <planner>
    <ignore_link/>
  </planner>
</robot>
