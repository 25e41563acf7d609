# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 22, 4 joints, 11 obstacles, draw 3
planar_chain:
  base: [0, 0]
  link_lengths: [12.955, 15.001, 9.323, 12.72]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150]]
