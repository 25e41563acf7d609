# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 63, 5 joints, 7 obstacles, draw 7
planar_chain:
  base: [0, 0]
  link_lengths: [6.953, 11.427, 12.786, 8.869, 9.965]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
