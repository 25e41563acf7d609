# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 101, 8 joints, 7 obstacles, draw 5
planar_chain:
  base: [0, 0]
  link_lengths: [8.118, 5.992, 5.006, 4.702, 4.633, 6.793, 7.771, 6.984]
  link_width: 1.853
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
