# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 7, 2 joints, 6 obstacles, draw 4
planar_chain:
  base: [0, 0]
  link_lengths: [26.785, 23.215]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150]]
