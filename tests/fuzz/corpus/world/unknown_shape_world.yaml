frame: world
objects:
  - {name: cone, shape: cone, radius: 0.05, xyz: [0.5, 0, 0.3]}
