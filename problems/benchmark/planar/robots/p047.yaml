# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 47, 3 joints, 6 obstacles, draw 1
planar_chain:
  base: [0, 0]
  link_lengths: [15.914, 15.909, 18.177]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150]]
