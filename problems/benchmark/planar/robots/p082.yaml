# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 82, 5 joints, 3 obstacles, draw 4
planar_chain:
  base: [0, 0]
  link_lengths: [12.61, 10.069, 6.204, 9.489, 11.629]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
