# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 13, 12 joints, 5 obstacles, draw 1
planar_chain:
  base: [0, 0]
  link_lengths: [4.931, 4.679, 4.801, 5.152, 4.71, 4.288, 2.528, 5.256, 2.621, 3.24, 3.282, 4.511]
  link_width: 1.011
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
