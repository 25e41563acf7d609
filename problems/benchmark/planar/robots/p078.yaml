# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 78, 3 joints, 7 obstacles, draw 0
planar_chain:
  base: [0, 0]
  link_lengths: [14.508, 18.599, 16.893]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150]]
