<?xml version="1.0"?>
<robot name="panda">
  <link name="panda_link0">
    <collision>
      <geometry><sphere radius="0.08"/></geometry>
      <origin xyz="0 0 0.05"/>
    </collision>
  </link>
  <link name="gripper_of_another_robot">
    <collision>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>
</robot>
