# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 51, 2 joints, 11 obstacles, draw 1
planar_chain:
  base: [0, 0]
  link_lengths: [29.228, 20.772]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150]]
