# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 90, 12 joints, 7 obstacles, draw 2
planar_chain:
  base: [0, 0]
  link_lengths: [3.025, 3.74, 3.269, 2.754, 4.543, 4.176, 4.543, 3.555, 5.7, 4.869, 4.61, 5.216]
  link_width: 1.102
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
