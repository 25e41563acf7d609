format_version: 1
robot: arm.urdf
world: world.yaml
angle_unit: rad
start: [0, 0]
goal: [0.5]
