# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 25, 5 joints, 9 obstacles, draw 0
planar_chain:
  base: [0, 0]
  link_lengths: [6.907, 8.172, 14.526, 11.843, 8.552]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
