# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 109, 10 joints, 6 obstacles, draw 2
planar_chain:
  base: [0, 0]
  link_lengths: [3.604, 5.357, 3.593, 5.604, 7.055, 3.354, 6.309, 6.184, 4.098, 4.841]
  link_width: 1.342
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
