# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 38, 3 joints, 4 obstacles, draw 9
planar_chain:
  base: [0, 0]
  link_lengths: [14.429, 15.808, 19.763]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150]]
