# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 104, 6 joints, 6 obstacles, draw 2
planar_chain:
  base: [0, 0]
  link_lengths: [7.1, 7.308, 6.86, 11.394, 11.78, 5.559]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
