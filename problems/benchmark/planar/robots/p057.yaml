# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 57, 14 joints, 3 obstacles, draw 1
planar_chain:
  base: [0, 0]
  link_lengths: [3.604, 3.209, 4.294, 2.711, 3.245, 2.1, 3.387, 4.59, 4.81, 3.36, 4.57, 3.731, 2.21, 4.179]
  link_width: 0.84
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
