# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 110, 12 joints, 9 obstacles, draw 1
planar_chain:
  base: [0, 0]
  link_lengths: [3.496, 5.024, 2.745, 4.196, 5.605, 4.309, 4.701, 3.667, 4.936, 5.327, 3.168, 2.825]
  link_width: 1.098
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
