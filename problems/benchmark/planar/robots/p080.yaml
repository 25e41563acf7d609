# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 80, 12 joints, 7 obstacles, draw 3
planar_chain:
  base: [0, 0]
  link_lengths: [5.511, 5.763, 3.614, 3.145, 3.344, 3.767, 3.958, 2.99, 6.105, 3.522, 3.728, 4.553]
  link_width: 1.196
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
