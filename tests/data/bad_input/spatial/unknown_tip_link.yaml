format_version: 1
robot: arm.urdf
tip_link: gripper
world: world.yaml
angle_unit: rad
start: [0]
goal: [0.5]
