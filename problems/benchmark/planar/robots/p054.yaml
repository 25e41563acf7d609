# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 54, 3 joints, 7 obstacles, draw 2
planar_chain:
  base: [0, 0]
  link_lengths: [14.36, 18.324, 17.316]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150]]
