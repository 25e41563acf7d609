# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 36, 10 joints, 6 obstacles, draw 2
planar_chain:
  base: [0, 0]
  link_lengths: [6.404, 6.258, 3.714, 3.608, 3.653, 5.353, 3.329, 4.794, 6.925, 5.962]
  link_width: 1.332
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
