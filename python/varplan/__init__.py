"""varplan: collision-free, short and safe paths for robot arms (the Python interface).

    import varplan
    result = varplan.plan("problems/planar/six_link_five_obstacles.yaml")
    print(result.status, result.path.shape, result.path_length)

Every call reads problems as ``varplan plan`` does and answers as it does: ``Result.to_json()``
is the CLI's result document. Invalid input raises ``InvalidInput`` (a ValueError) with the
file:line message; anything else that stops a call raises ``PlanningError``. Calls release the
GIL while they plan, so Python threads plan in parallel. docs/python.md has the whole interface.
"""

import json

import numpy as np

from . import _varplan
from ._problem import Problem, source_arguments
from ._result import Result

InvalidInput = _varplan.InvalidInput
PlanningError = _varplan.PlanningError

__all__ = [
    "InvalidInput",
    "PlanningError",
    "Planner",
    "Problem",
    "Result",
    "check",
    "check_path",
    "distance",
    "plan",
    "plugins",
]


def plan(problem, set=None, trajectory=False):
    """Plans a problem (a file path or a Problem); ``set`` maps the CLI's dotted paths to values
    (``{"plugins.collision": "bullet"}``); ``trajectory`` also times the path (``--trajectory``)."""
    return Result(_varplan.plan(*source_arguments(problem, set), trajectory), problem, set)


class Planner:
    """Loads a problem's robot, world and plugins once, then plans many start/goal queries.

    ``plan(start, goal)`` takes configurations in the problem's units; everything else (the
    world, plugins, parameters) is the problem's. One Planner may serve several threads.
    """

    def __init__(self, problem, set=None):
        self.problem = problem
        self._overrides = set
        self._session = _varplan.PlannerSession(*source_arguments(problem, set))

    @property
    def dof(self):
        return self._session.dof

    @property
    def joint_names(self):
        return list(self._session.joint_names)

    def plan(self, start, goal, trajectory=False):
        start = np.asarray(start, dtype=np.float64).ravel().tolist()
        goal = np.asarray(goal, dtype=np.float64).ravel().tolist()
        # The problem's own start and goal stay in the problem: the viewer gets the query's.
        overrides = dict(self._overrides or {}, start=start, goal=goal)
        return Result(self._session.plan(start, goal, trajectory), self.problem, overrides)


def check(problem, set=None):
    """``varplan check``: plugins, sizes and both ends' clearance, as a dict. Raises InvalidInput
    for an invalid problem, a start or goal in collision or outside the joint limits among them."""
    report = json.loads(_varplan.check(*source_arguments(problem, set)))
    if not report["ok"]:
        raise InvalidInput(report["message"])
    return report


class Distance:
    """The least distance at one configuration: ``distance`` (world units, < 0 penetration),
    ``closest`` (the bodies, in words), witness points ``point_a`` (on the robot) and
    ``point_b``, ``normal``, and ``gradient`` (d distance / dq, per angle_unit) as arrays."""

    def __init__(self, doc):
        self.distance = doc["distance"]
        self.closest = doc["closest"]
        self.point_a = np.asarray(doc["point_a"], dtype=np.float64)
        self.point_b = np.asarray(doc["point_b"], dtype=np.float64)
        self.normal = np.asarray(doc["normal"], dtype=np.float64)
        self.gradient = np.asarray(doc["gradient"], dtype=np.float64)

    def __repr__(self):
        return "varplan.Distance(%.6g, %r)" % (self.distance, self.closest)


def distance(problem, q, set=None):
    """The least distance of the robot at configuration ``q`` (problem units) in the problem's world."""
    q = np.asarray(q, dtype=np.float64).ravel().tolist()
    return Distance(json.loads(_varplan.distance(*source_arguments(problem, set), q)))


def check_path(problem, path, set=None):
    """``varplan check --path``: a path (array (points, dof), or a Result) certified and densely
    sampled with the problem's backend. A dict: certified, sampled, closest, within_limits,
    exact_ends, free."""
    if isinstance(path, Result):
        path = path.path
    points = np.asarray(path, dtype=np.float64)
    if points.ndim != 2:
        raise InvalidInput("check_path: the path must be a 2-D array (points, dof)")
    return json.loads(_varplan.audit(*source_arguments(problem, set), points.tolist()))


def plugins():
    """Every registered plugin: kind, name, library, description and parameters."""
    return json.loads(_varplan.plugins())
