# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 83, 5 joints, 11 obstacles, draw 11
planar_chain:
  base: [0, 0]
  link_lengths: [9.381, 9.873, 9.613, 8.253, 12.88]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
