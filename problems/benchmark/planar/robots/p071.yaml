# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 71, 3 joints, 9 obstacles, draw 4
planar_chain:
  base: [0, 0]
  link_lengths: [16.755, 16.025, 17.22]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150]]
