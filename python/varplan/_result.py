"""varplan.Result: the result document of a plan, with its paths as NumPy arrays."""

import json
import os

import numpy as np


def _path_array(points, dof):
    return np.asarray(points, dtype=np.float64).reshape(len(points), dof)


class Result:
    """What ``varplan plan`` writes, read as Python objects.

    ``status`` is the contract's string ("success", "no_seed", "no_goal", "optimizer_failed");
    ``path`` and ``seed_path`` are float64 arrays of shape (points, dof) in the problem's
    units; ``json`` is the whole document and ``to_json()`` its text, exactly the CLI's.
    """

    def __init__(self, text, problem=None, overrides=None):
        self._text = text
        self._overrides = overrides
        self.json = json.loads(text)
        self.problem = problem
        doc = self.json
        self.status = doc["status"]
        self.message = doc.get("message", "")
        self.dof = doc.get("dof", 0)
        self.joint_names = list(doc.get("joint_names", []))
        self.angle_unit = doc.get("angle_unit", "")
        self.path = _path_array(doc.get("path", []), self.dof)
        self.seed_path = _path_array(doc.get("seed_path", []), self.dof)
        self.parameters = dict(doc.get("parameters", {}))
        self.trajectory = doc.get("trajectory")

    @property
    def ok(self):
        return self.status == "success"

    def _stage(self, name):
        stage = self.json.get(name)
        return stage if isinstance(stage, dict) else None

    def _returned_stage(self):
        for name in ("optimized", "shortened", "seed"):
            stage = self._stage(name)
            if stage is not None and "path_length" in stage:
                return stage
        return None

    @property
    def path_length(self):
        """Length of the returned path (angle_unit), None when there is none."""
        stage = self._returned_stage()
        return stage["path_length"] if stage else None

    @property
    def seed_length(self):
        stage = self._stage("seed")
        return stage.get("path_length") if stage else None

    @property
    def min_distance(self):
        """Certified least distance of the returned path (world units)."""
        return self.json.get("clearance", {}).get("min_distance")

    @property
    def timings(self):
        """Seconds per stage that ran: seed, shortened, optimized, trajectory."""
        out = {}
        for name in ("seed", "shortened", "optimized", "trajectory"):
            stage = self._stage(name)
            if stage is not None and "time_s" in stage:
                out[name] = stage["time_s"]
        return out

    def to_json(self):
        return self._text

    def view(self, output):
        """Writes the 3D viewer page of this result (``varplan view``) to ``output``."""
        from . import _varplan
        from ._problem import source_arguments

        _varplan.view(*source_arguments(self.problem, self._overrides), self._text, os.fspath(output))
        return output

    def __repr__(self):
        length = self.path_length
        return "varplan.Result(status=%r, points=%d, path_length=%s)" % (
            self.status,
            len(self.path),
            "None" if length is None else "%.6g" % length,
        )
