# Made by tools/design/generate_planar_benchmark.py --seed 1000: problem 75, 10 joints, 11 obstacles, draw 0
planar_chain:
  base: [0, 0]
  link_lengths: [3.452, 4.235, 6.611, 4.573, 5.65, 4.007, 4.677, 7.552, 3.776, 5.468]
  link_width: 1.381
  joint_limits: [[-180, 180], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150], [-150, 150]]
