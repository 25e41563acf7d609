# A 16-joint snake (pitch and yaw joints alternating) moves from curled back behind it
# to threading its head through a window in a wall in front of it.
format_version: 1
robot: ../../robots/spatial/snake_16.urdf
world: ../../worlds/spatial/window_wall.yaml
angle_unit: deg
start: [0, 0, -20, 0, -25, 0, -25, 0, -25, 0, -25, 0, -25, 0, 0, 0]
goal: [0, 0, 25, 0, 25, 0, 25, 0, 15, 0, 0, 0, 0, 0, 0, 0]
plugins:
  collision: bullet
# With plugins.seed: sbl this snake needs seed_planner.sbl.rho: 60 (SBL's default 30 deg
# found no seed within 50000 milestones); the default pipeline's OMPL RRTConnect needs nothing.
