# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 115, 6 joints, 8 obstacles, draw 4
planar_chain:
  base: [0, 0]
  link_lengths: [6.944, 5.165, 9.514, 7.518, 9.601, 11.257]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
