# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 17, 12 joints, 9 obstacles, draw 9
planar_chain:
  base: [0, 0]
  link_lengths: [5.071, 3.599, 4.743, 3.373, 2.605, 3.125, 4.71, 4.776, 4.325, 4.884, 4.895, 3.894]
  link_width: 1.042
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
