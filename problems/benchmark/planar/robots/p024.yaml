# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 24, 2 joints, 10 obstacles, draw 0
planar_chain:
  base: [0, 0]
  link_lengths: [25.991, 24.009]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150]]
