"""Plans a bundled problem and one built in code, and prints what a user looks at first.

    PYTHONPATH=build/release/python /usr/bin/python3 python/examples/plan_and_inspect.py

Run from the repository's root (the problem paths are relative to it).
"""

import varplan

# A problem file, as `varplan plan` reads it.
result = varplan.plan("problems/planar/six_link_five_obstacles.yaml")
print(result.status, "-", result.message or "no message")
print("path: %d points x %d joints (%s)" % (result.path.shape[0], result.path.shape[1], result.angle_unit))
print("length %.1f (seed %.1f), least distance %.3f" % (result.path_length, result.seed_length,
                                                       result.min_distance))

# The same robot and world with another goal, built in code; the world given as polygons.
problem = varplan.Problem(
    robot="robots/planar/six_link.yaml",
    world={"polygons": [[[20, 15], [26, 15], [26, 25], [20, 25]]], "bounds": [-54, -54, 54, 54]},
    start=[0, 0, 0, 0, 0, 0],
    goal=[90, 0, 0, 0, 0, 0],
    angle_unit="deg",
    clearance=1.0,
)
print("distance at the start:", varplan.distance(problem, problem.document["start"]))
planned = varplan.plan(problem)
audit = varplan.check_path(problem, planned)
print(planned, "- independently sampled least distance %.3f" % audit["sampled"])
if not (planned.ok and audit["free"]):
    raise SystemExit("the planned path is not a certified success")

# Many queries on one robot and world: load once.
planner = varplan.Planner(problem)
for goal in ([90, 0, 0, 0, 0, 0], [-90, 10, 10, 10, 10, 10]):
    print(goal, planner.plan(problem.document["start"], goal).status)
