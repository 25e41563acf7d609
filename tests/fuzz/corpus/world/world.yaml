frame: world
objects:
  - {name: ball, shape: sphere, radius: 0.05, xyz: [0.5, 0, 0.3]}
