format_version: 1
robot: arm.urdf
world: world.yaml
angle_unit: rad
start: [0]
goal_pose:
  link: gripper
  position: [0.5, 0, 0.5]
  rpy: [0, 0, 0]
