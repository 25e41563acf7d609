# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 55, 3 joints, 7 obstacles, draw 0
planar_chain:
  base: [0, 0]
  link_lengths: [10.773, 21.526, 17.701]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150]]
