format_version: 1
robot: spatial/arm.urdf
world: spatial/world.yaml
angle_unit: rad
start: [0]
goal: [0.5]
goal_pose:
  link: link1
  position: [0.5, 0, 0.5]
  rpy: [0, 0, 0]
