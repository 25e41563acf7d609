# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 112, 6 joints, 6 obstacles, draw 2
planar_chain:
  base: [0, 0]
  link_lengths: [5.56, 10.581, 8.626, 7.976, 5.531, 11.726]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
