# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 12, 8 joints, 6 obstacles, draw 1
planar_chain:
  base: [0, 0]
  link_lengths: [4.621, 5.867, 6.895, 5.567, 7.125, 6.011, 6.819, 7.096]
  link_width: 1.848
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
