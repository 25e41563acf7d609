# A 7-DOF arm of primitive geometry moves its hand from above the table on its right to
# inside the shelf's lower bay.
format_version: 1
robot: ../../robots/spatial/seven_dof_arm.urdf
srdf: ../../robots/spatial/seven_dof_arm.srdf
world: ../../worlds/spatial/shelf_and_post.yaml
angle_unit: deg
start: [-90, 40, 0, 60, 0, 40, 0]
goal: [0, 55, 0, 70, 0, -35, 0]
plugins:
  collision: fcl
