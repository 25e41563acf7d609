# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 1, 2 joints, 5 obstacles, draw 0
planar_chain:
  base: [0, 0]
  link_lengths: [30.721, 19.279]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150]]
