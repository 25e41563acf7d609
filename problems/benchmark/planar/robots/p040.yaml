# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 40, 6 joints, 5 obstacles, draw 0
planar_chain:
  base: [0, 0]
  link_lengths: [5.851, 9.268, 9.062, 10.978, 10.047, 4.793]
  link_width: 1.917
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
