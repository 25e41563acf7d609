# The KUKA LBR iiwa 14 R820 (robots/kuka_iiwa14: URDF, SRDF and collision meshes with
# their licence) reaches into the lower bay of the bundled shelf from beside the table.
format_version: 1
robot: ../../robots/kuka_iiwa14/lbr_iiwa_14_r820.urdf
srdf: ../../robots/kuka_iiwa14/lbr_iiwa_14_r820.srdf
world: ../../worlds/spatial/shelf_and_post.yaml
angle_unit: rad
start: [-1.4, 0.5, 0, -1.2, 0, 0.9, 0]
goal: [0, 0.9, 0, -1.1, 0, -0.5, 0]
plugins:
  collision: bullet
