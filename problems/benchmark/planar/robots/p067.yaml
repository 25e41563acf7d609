# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 67, 2 joints, 7 obstacles, draw 1
planar_chain:
  base: [0, 0]
  link_lengths: [23.799, 26.201]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150]]
