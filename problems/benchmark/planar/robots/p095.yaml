# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 95, 5 joints, 9 obstacles, draw 2
planar_chain:
  base: [0, 0]
  link_lengths: [13.335, 12.623, 7.781, 9.061, 7.201]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
