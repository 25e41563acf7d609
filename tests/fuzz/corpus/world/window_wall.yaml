# A wall with a window in front of a snake robot, a post behind it and a ball above.
frame: world
objects:
  - {name: wall_below, shape: box, size: [0.04, 1.2, 0.45], xyz: [0.5, 0, 0.225]}
  - {name: wall_above, shape: box, size: [0.04, 1.2, 0.65], xyz: [0.5, 0, 1.075]}
  - {name: wall_left, shape: box, size: [0.04, 0.48, 0.3], xyz: [0.5, 0.36, 0.6]}
  - {name: wall_right, shape: box, size: [0.04, 0.48, 0.3], xyz: [0.5, -0.36, 0.6]}
  - {name: post, shape: cylinder, radius: 0.04, length: 1.2, xyz: [-0.3, -0.2, 0.6]}
  - {name: ball, shape: sphere, radius: 0.08, xyz: [0.2, 0.25, 0.95]}
  - {name: floor, shape: box, size: [2, 2, 0.02], xyz: [0, 0, -0.03]}
