# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 87, 5 joints, 6 obstacles, draw 2
planar_chain:
  base: [0, 0]
  link_lengths: [10.889, 11.833, 5.488, 10.953, 10.837]
  link_width: 2.0
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
