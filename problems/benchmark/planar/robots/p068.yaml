# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 68, 10 joints, 4 obstacles, draw 0
planar_chain:
  base: [0, 0]
  link_lengths: [4.845, 4.609, 5.51, 4.78, 5.105, 3.149, 3.967, 5.375, 6.767, 5.893]
  link_width: 1.26
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
