# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 100, 2 joints, 9 obstacles, draw 1
planar_chain:
  base: [0, 0]
  link_lengths: [30.0, 20.0]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150]]
