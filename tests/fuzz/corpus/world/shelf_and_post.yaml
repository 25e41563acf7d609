# A table, a two-board shelf in front of the arm, a post beside it and a ball above.
frame: world
objects:
  - {name: table, shape: box, size: [1.6, 1.2, 0.04], xyz: [0.3, 0, -0.04]}
  - {name: shelf_bottom, shape: box, size: [0.3, 0.8, 0.02], xyz: [0.65, 0, 0.35]}
  - {name: shelf_middle, shape: box, size: [0.3, 0.8, 0.02], xyz: [0.65, 0, 0.7]}
  - {name: shelf_side_left, shape: box, size: [0.3, 0.02, 0.7], xyz: [0.65, 0.41, 0.35]}
  - {name: shelf_side_right, shape: box, size: [0.3, 0.02, 0.7], xyz: [0.65, -0.41, 0.35]}
  - {name: post, shape: cylinder, radius: 0.04, length: 1.0, xyz: [0.0, 0.5, 0.5]}
  - {name: ball, shape: sphere, radius: 0.08, xyz: [0.3, -0.3, 1.05]}
  - {name: rail, shape: capsule, radius: 0.025, length: 0.6, xyz: [-0.35, 0, 0.6], rpy: [1.5707963267948966, 0, 0]}
