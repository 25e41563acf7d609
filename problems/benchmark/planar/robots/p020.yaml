# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 20, 3 joints, 6 obstacles, draw 4
planar_chain:
  base: [0, 0]
  link_lengths: [10.668, 20.982, 18.349]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150]]
