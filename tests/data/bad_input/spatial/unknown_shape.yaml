format_version: 1
robot: arm.urdf
world: unknown_shape_world.yaml
angle_unit: rad
start: [0]
goal: [0.5]
