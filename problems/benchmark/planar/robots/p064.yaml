# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 64, 5 joints, 11 obstacles, draw 0
planar_chain:
  base: [0, 0]
  link_lengths: [13.262, 10.778, 9.268, 8.136, 8.555]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
