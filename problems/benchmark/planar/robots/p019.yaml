# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 19, 2 joints, 4 obstacles, draw 3
planar_chain:
  base: [0, 0]
  link_lengths: [27.985, 22.015]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150]]
