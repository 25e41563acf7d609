# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 58, 6 joints, 4 obstacles, draw 0
planar_chain:
  base: [0, 0]
  link_lengths: [10.536, 7.563, 6.775, 11.656, 7.159, 6.312]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
