# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 30, 2 joints, 8 obstacles, draw 2
planar_chain:
  base: [0, 0]
  link_lengths: [23.295, 26.705]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150]]
