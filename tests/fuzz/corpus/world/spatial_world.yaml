frame: world
objects:
  - {name: table,  shape: box,      size: [1.2, 0.8, 0.05], xyz: [0.6, 0, -0.03], rpy: [0, 0, 0]}
  - {name: ball,   shape: sphere,   radius: 0.08,           xyz: [0.4, 0.3, 0.5]}
  - {name: post,   shape: cylinder, radius: 0.05, length: 0.9, xyz: [0.3, -0.4, 0.45]}
  - {name: pill,   shape: capsule,  radius: 0.04, length: 0.3,  xyz: [0.5, 0.0, 0.8], rpy: [1.5707963267948966, 0, 0]}
