world:
  collision_objects:
    - id: thing
      primitives: [{type: cone, dimensions: [1, 2]}]
      primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]
