# The KUKA LBR iiwa 14 R820 of ../shared/data (URDF, SRDF and collision meshes used in
# place) reaches into the lower bay of the bundled shelf from beside the table.
format_version: 1
robot: ../../../shared/data/robots/kuka_iiwa14/lbr_iiwa_14_r820.urdf
srdf: ../../../shared/data/robots/kuka_iiwa14/lbr_iiwa_14_r820.srdf
world: ../../worlds/spatial/shelf_and_post.yaml
angle_unit: rad
start: [-1.4, 0.5, 0, -1.2, 0, 0.9, 0]
goal: [0, 0.9, 0, -1.1, 0, -0.5, 0]
plugins:
  collision: bullet
variational:
  mesh_points: 100
