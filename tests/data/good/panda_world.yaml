# A floor below the Panda's base and a post beside its swept path.
frame: world
objects:
  - {name: floor, shape: box, size: [1.6, 1.6, 0.05], xyz: [0, 0, -0.1]}
  - {name: post,  shape: cylinder, radius: 0.04, length: 0.8, xyz: [0.45, 0.35, 0.4]}
