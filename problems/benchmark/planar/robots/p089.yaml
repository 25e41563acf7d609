# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 89, 8 joints, 5 obstacles, draw 0
planar_chain:
  base: [0, 0]
  link_lengths: [9.14, 6.733, 6.071, 6.352, 4.699, 8.244, 4.377, 4.383]
  link_width: 1.751
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
