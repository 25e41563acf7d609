<?xml version="1.0"?>
<robot name="panda">
  <link name="panda_link0">
    <collision>
      <geometry>
        <box size="0.1 0.1 0.1"/>
      </geometry>
    </collision>
  </link>
</robot>
