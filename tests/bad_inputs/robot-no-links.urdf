<?xml version="1.0"?>
<robot name="nolinks">
</robot>
