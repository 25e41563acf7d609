# The seven_dof_shelf problem with its goal given as the hand's pose there (varplan goal-pose):
# the hand inside the shelf's lower bay, pointing along +x.
format_version: 1
robot: ../../../robots/spatial/seven_dof_arm.urdf
srdf: ../../../robots/spatial/seven_dof_arm.srdf
world: ../../../worlds/spatial/shelf_and_post.yaml
angle_unit: deg
start: [-90, 40, 0, 60, 0, 40, 0]
goal_pose:
  link: hand
  position: [0.85532163543119344, 0, 0.44]
  orientation: [0, 0.70710678118654746, 0, 0.70710678118654757]
plugins:
  collision: fcl
