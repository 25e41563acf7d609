# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 9, 4 joints, 4 obstacles, draw 1
planar_chain:
  base: [0, 0]
  link_lengths: [7.291, 16.702, 14.251, 11.756]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150]]
