# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 118, 5 joints, 7 obstacles, draw 1
planar_chain:
  base: [0, 0]
  link_lengths: [10.915, 10.878, 8.727, 9.306, 10.174]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
