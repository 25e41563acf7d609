# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 103, 10 joints, 9 obstacles, draw 11
planar_chain:
  base: [0, 0]
  link_lengths: [5.35, 5.458, 6.06, 3.392, 5.392, 3.152, 3.485, 6.572, 6.362, 4.778]
  link_width: 1.261
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
