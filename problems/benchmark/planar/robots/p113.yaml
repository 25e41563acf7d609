# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 113, 2 joints, 8 obstacles, draw 2
planar_chain:
  base: [0, 0]
  link_lengths: [24.879, 25.121]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150]]
