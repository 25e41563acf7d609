# The Panda among the spatial test world's primitives, its links modelled by VAMP's spherized
# Panda (robots/panda/panda_spherized.urdf), completed where it leaves the meshes uncovered.
format_version: 1
robot: ../../../robots/panda/panda.urdf
srdf: ../../../robots/panda/panda.srdf
world: panda_world.yaml
angle_unit: deg
start: [0, -45, 0, -135, 0, 90, 45]
goal: [60, -30, 0, -120, 0, 90, 45]
plugins:
  collision: spheres
collision_backend:
  spheres:
    sphere_file: ../../../robots/panda/panda_spherized.urdf
