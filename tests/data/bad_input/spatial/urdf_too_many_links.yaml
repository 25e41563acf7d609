format_version: 1
robot: too_many_links.urdf
world: world.yaml
angle_unit: rad
start: [0]
goal: [0.5]
