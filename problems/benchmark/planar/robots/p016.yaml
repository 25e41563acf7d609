# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 16, 8 joints, 8 obstacles, draw 7
planar_chain:
  base: [0, 0]
  link_lengths: [7.531, 6.595, 7.555, 4.688, 7.174, 4.143, 8.318, 3.996]
  link_width: 1.598
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
