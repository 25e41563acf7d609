# Made by tools/design/generate_planar_case.py --seed 1 (draw 22).
polygons:
  - [[5.54, -1.25], [5.15, -2.81], [6.48, -3.14], [6.87, -1.58]]
bounds: [-12.0, -12.0, 12.0, 12.0]
