# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 91, 8 joints, 4 obstacles, draw 2
planar_chain:
  base: [0, 0]
  link_lengths: [6.667, 6.952, 6.206, 7.389, 7.501, 3.42, 6.114, 5.751]
  link_width: 1.368
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
