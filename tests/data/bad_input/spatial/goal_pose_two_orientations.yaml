format_version: 1
robot: arm.urdf
world: world.yaml
angle_unit: rad
start: [0]
goal_pose:
  link: link1
  position: [0.5, 0, 0.5]
  orientation: [0, 0, 0, 1]
  rpy: [0, 0, 0]
