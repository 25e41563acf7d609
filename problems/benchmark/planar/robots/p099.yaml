# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 99, 10 joints, 7 obstacles, draw 2
planar_chain:
  base: [0, 0]
  link_lengths: [3.984, 5.646, 5.73, 3.668, 4.747, 6.097, 5.124, 5.507, 6.094, 3.403]
  link_width: 1.361
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
