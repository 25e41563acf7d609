<?xml version="1.0"?>
<robot name="panda">
  <link name="panda_link0">
    <collision>
</robot>
