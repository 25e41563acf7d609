# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 76, 8 joints, 6 obstacles, draw 0
planar_chain:
  base: [0, 0]
  link_lengths: [4.504, 6.212, 8.558, 6.843, 3.965, 5.986, 6.437, 7.494]
  link_width: 1.586
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
