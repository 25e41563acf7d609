# A box with a negative edge: refused at import, not written into a world.
world:
  collision_objects:
    - id: thing
      primitives: [{type: box, dimensions: [1, -2, 1]}]
      primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]
