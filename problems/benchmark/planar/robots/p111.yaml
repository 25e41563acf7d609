# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 111, 5 joints, 4 obstacles, draw 0
planar_chain:
  base: [0, 0]
  link_lengths: [7.857, 12.565, 7.395, 9.926, 12.257]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
