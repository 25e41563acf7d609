# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 32, 10 joints, 9 obstacles, draw 5
planar_chain:
  base: [0, 0]
  link_lengths: [6.323, 5.304, 4.11, 4.353, 4.67, 4.349, 7.401, 3.465, 4.778, 5.246]
  link_width: 1.386
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
