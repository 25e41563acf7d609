# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 4, 10 joints, 10 obstacles, draw 1
planar_chain:
  base: [0, 0]
  link_lengths: [3.285, 5.635, 4.948, 5.445, 5.323, 5.842, 6.372, 5.851, 4.188, 3.111]
  link_width: 1.244
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
