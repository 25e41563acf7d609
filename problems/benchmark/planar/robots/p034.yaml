# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 34, 2 joints, 6 obstacles, draw 3
planar_chain:
  base: [0, 0]
  link_lengths: [31.183, 18.817]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150]]
