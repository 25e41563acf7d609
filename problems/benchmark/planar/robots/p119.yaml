# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 119, 2 joints, 3 obstacles, draw 2
planar_chain:
  base: [0, 0]
  link_lengths: [21.609, 28.391]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150]]
