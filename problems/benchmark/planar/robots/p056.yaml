# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 56, 3 joints, 5 obstacles, draw 3
planar_chain:
  base: [0, 0]
  link_lengths: [12.718, 21.888, 15.394]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150]]
