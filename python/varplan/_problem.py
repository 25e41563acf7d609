"""varplan.Problem: a problem built in code, with the problem file's keys."""

import json
import os

import numpy as np


def _plain(value):
    """The value with NumPy arrays and scalars turned into lists and floats, for JSON."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    return value


class Problem:
    """A planning problem built in code instead of read from a file.

    Every keyword is a key of the problem file (docs/problem-format.md), with the same
    meaning: ``robot`` a robot file or the robot document itself (a dict, ``{"planar_chain":
    {...}}``), ``world`` a world file or the world document (``{"polygons": [...]}`` for a
    planar world, ``{"objects": [...]}`` for a spatial one), ``start``, ``goal`` (lists or
    NumPy arrays), and any section as a nested dict (``plugins={"collision": "bullet"}``,
    ``variational={"max_iterations": 50}``). Relative paths start at ``folder`` (the current
    directory when the problem is made).
    """

    def __init__(self, robot, world, start, goal=None, *, folder=None, **keys):
        document = {"format_version": 1, "robot": robot, "world": world, "start": start}
        if goal is not None:
            document["goal"] = goal
        document.update(keys)
        self.document = _plain(document)
        self.folder = os.path.abspath(folder if folder is not None else os.getcwd())

    def to_yaml(self):
        """The problem as a document the loader reads (JSON is YAML's flow form)."""
        return json.dumps(self.document, indent=2)

    def __repr__(self):
        return "varplan.Problem(%s)" % ", ".join("%s=%r" % kv for kv in self.document.items())


def set_arguments(overrides):
    """The CLI's ``--set section.key=value`` arguments for a dict of dotted paths to values."""
    arguments = []
    for path, value in (overrides or {}).items():
        if isinstance(value, str):
            text = value
        else:
            text = json.dumps(_plain(value))
        arguments.append("%s=%s" % (path, text))
    return arguments


def source_arguments(problem, overrides):
    """(file, text, folder, sets): what the compiled module's calls take."""
    sets = set_arguments(overrides)
    if isinstance(problem, Problem):
        return ("", problem.to_yaml(), problem.folder, sets)
    if isinstance(problem, (str, os.PathLike)):
        return (os.fspath(problem), "", "", sets)
    raise TypeError("problem must be a file path or a varplan.Problem, not %s" % type(problem).__name__)
