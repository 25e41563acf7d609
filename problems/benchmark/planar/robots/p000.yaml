# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 0, 10 joints, 4 obstacles, draw 3
planar_chain:
  base: [0, 0]
  link_lengths: [5.792, 3.464, 4.499, 4.968, 5.24, 7.05, 3.591, 5.797, 4.545, 5.053]
  link_width: 1.386
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
