frame: world
objects:
  - {name: thing, shape: mesh, file: not_a_mesh.stl, xyz: [2, 2, 2]}
