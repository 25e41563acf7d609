# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 108, 5 joints, 10 obstacles, draw 0
planar_chain:
  base: [0, 0]
  link_lengths: [10.593, 9.739, 7.293, 12.23, 10.145]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
