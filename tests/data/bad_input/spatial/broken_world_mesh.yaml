format_version: 1
robot: arm.urdf
world: broken_mesh_world.yaml
angle_unit: rad
start: [0]
goal: [0.5]
