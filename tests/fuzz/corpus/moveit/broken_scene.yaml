world:
  collision_objects:
    - id: thing
      primitives: [{type: cone, dimensions: [1, 2]}]
      primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]

----
start_state:
  joint_state: {name: [j1], position: [0]}
goal_constraints:
  - joint_constraints: [{joint_name: j1, position: 0.5}]
