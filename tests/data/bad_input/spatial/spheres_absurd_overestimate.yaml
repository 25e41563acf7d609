format_version: 1
robot: arm.urdf
world: world.yaml
angle_unit: rad
start: [0]
goal: [0.5]
plugins:
  collision: spheres
collision_backend:
  spheres:
    max_overestimate: 0.000001
