# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 98, 4 joints, 8 obstacles, draw 0
planar_chain:
  base: [0, 0]
  link_lengths: [9.775, 14.806, 12.857, 12.562]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150]]
