format_version: 1
robot: arm_missing_mesh.urdf
world: world.yaml
angle_unit: rad
start: [0]
goal: [0.5]
