# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 81, 12 joints, 7 obstacles, draw 1
planar_chain:
  base: [0, 0]
  link_lengths: [4.607, 5.036, 4.024, 3.935, 3.672, 4.341, 3.255, 2.923, 3.237, 4.931, 5.11, 4.929]
  link_width: 1.169
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
