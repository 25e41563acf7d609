<?xml version="1.0"?>
<robot name="panda">
  <link name="panda_link8">
    <collision>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
</robot>
