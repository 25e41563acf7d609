# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 42, 5 joints, 7 obstacles, draw 0
planar_chain:
  base: [0, 0]
  link_lengths: [9.009, 8.092, 10.864, 10.551, 11.485]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
