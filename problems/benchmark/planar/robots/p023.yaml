# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 23, 12 joints, 8 obstacles, draw 5
planar_chain:
  base: [0, 0]
  link_lengths: [4.901, 4.099, 2.924, 3.544, 4.674, 5.277, 3.657, 3.706, 3.818, 3.423, 5.649, 4.327]
  link_width: 1.17
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
