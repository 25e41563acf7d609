"""The Python package against the CLI and against hand-computed geometry.

Run by CTest with PYTHONPATH at the build tree's python folder, VARPLAN_CLI the build's
varplan executable, and the repository as the working directory.
"""

import json
import os
import subprocess
import tempfile
import threading
import unittest

import numpy as np

import varplan

PLANAR = "problems/planar/six_link_five_obstacles.yaml"
CLI = os.environ.get("VARPLAN_CLI", "varplan")
TIME_KEYS = ("time_s", "wall_s", "search_time_s")


def without_times(value):
    """The document with every timing field removed (they differ between any two runs)."""
    if isinstance(value, dict):
        return {k: without_times(v) for k, v in value.items() if k not in TIME_KEYS}
    if isinstance(value, list):
        return [without_times(v) for v in value]
    return value


def one_link(q, **keys):
    """A 10 x 2 link from the origin and a 2 x 2 square from x = 15 to 17 (distance 5 at q = 0)."""
    robot = {"planar_chain": {"base": [0, 0], "link_lengths": [10.0], "link_width": 2,
                              "joint_limits": [[-180, 180]]}}
    world = {"polygons": [[[15, -1], [17, -1], [17, 1], [15, 1]]], "bounds": [-30, -30, 30, 30]}
    return varplan.Problem(robot=robot, world=world, start=q, goal=[120.0], angle_unit="deg", **keys)


def cli_json(problem_file, *extra):
    with tempfile.TemporaryDirectory() as folder:
        out = os.path.join(folder, "result.json")
        subprocess.run([CLI, "plan", problem_file, "--quiet", "--json", out, *extra], check=False)
        with open(out) as f:
            return json.load(f)


class PlanTest(unittest.TestCase):
    def test_planar_file_succeeds_with_exact_ends(self):
        result = varplan.plan(PLANAR)
        self.assertEqual(result.status, "success")
        self.assertEqual(result.path.dtype, np.float64)
        self.assertEqual(result.path.shape[1], 6)
        self.assertEqual(result.joint_names, ["joint%d" % k for k in range(1, 7)])
        self.assertEqual(result.path[0].tolist(), [45.7, -37.8, 39.4, -34.2, 35.8, 22.6])
        self.assertEqual(result.path[-1].tolist(), [-81.7, -21.6, -21.2, 17.4, 14.0, 36.7])
        self.assertLess(result.path_length, result.seed_length)
        self.assertGreater(result.min_distance, 0.0)
        self.assertIn("seed", result.timings)
        # The message says in words what happened; the solver's codes stay in the detail field.
        self.assertRegex(result.message, r"^(optimised|kept the (shortened )?seed): [0-9.]+ -> .* deg")
        self.assertNotIn("KIN_", result.message)

    def test_result_equals_the_cli_apart_from_times(self):
        result = varplan.plan(PLANAR, trajectory=True)
        self.assertEqual(without_times(json.loads(result.to_json())),
                         without_times(cli_json(PLANAR, "--trajectory")))

    def test_set_takes_python_values(self):
        result = varplan.plan(PLANAR, set={"plugins.solver": "none", "plugins.shortener": "none",
                                           "seed_planner.rng_seed": 7})
        cli = cli_json(PLANAR, "--set", "plugins.solver=none", "--set", "plugins.shortener=none",
                       "--set", "seed_planner.rng_seed=7")
        self.assertEqual(without_times(result.json), without_times(cli))
        self.assertIsNone(result.json["optimized"])
        np.testing.assert_array_equal(result.path, result.seed_path)

    def test_urdf_problem_with_bullet(self):
        result = varplan.plan("problems/spatial/seven_dof_shelf.yaml", set={"plugins.collision": "bullet"})
        self.assertEqual(result.status, "success")
        self.assertEqual(result.json["plugins"]["collision"], "bullet")
        audit = varplan.check_path("problems/spatial/seven_dof_shelf.yaml", result)
        self.assertTrue(audit["free"] and audit["exact_ends"], audit)


class ProblemInCodeTest(unittest.TestCase):
    def test_planned_and_certified_by_an_independent_audit(self):
        problem = one_link([0.0])
        result = varplan.plan(problem)
        self.assertEqual(result.status, "success")
        self.assertEqual(result.json["problem"], "")
        self.assertEqual(result.path[0].tolist(), [0.0])
        self.assertEqual(result.path[-1].tolist(), [120.0])
        audit = varplan.check_path(problem, result.path)
        self.assertTrue(audit["free"] and audit["exact_ends"], audit)

    def test_numpy_values_and_sections(self):
        problem = one_link(np.array([0.0]), variational={"max_iterations": np.int64(5)})
        result = varplan.plan(problem)
        self.assertEqual(result.parameters["variational.max_iterations"], 5)


class DistanceTest(unittest.TestCase):
    def test_hand_computed_distances(self):
        self.assertAlmostEqual(varplan.distance(one_link([0.0]), [0.0]).distance, 5.0, places=9)
        # Turned 90 degrees the link spans x in [-1, 1]: its corner (1, 0) is 14 from x = 15.
        self.assertAlmostEqual(varplan.distance(one_link([0.0]), [90.0]).distance, 14.0, places=9)

    def test_gradient_against_finite_differences(self):
        problem = one_link([0.0])
        q, h = 20.0, 1e-4
        d = varplan.distance(problem, [q])
        numeric = (varplan.distance(problem, [q + h]).distance
                   - varplan.distance(problem, [q - h]).distance) / (2 * h)
        self.assertEqual(d.gradient.shape, (1,))
        self.assertAlmostEqual(d.gradient[0], numeric, delta=1e-6 * max(1.0, abs(numeric)))
        self.assertIn("obstacle", d.closest)


class ErrorTest(unittest.TestCase):
    def test_missing_file_names_it(self):
        with self.assertRaises(varplan.InvalidInput) as caught:
            varplan.plan("no/such/problem.yaml")
        self.assertIn("no/such/problem.yaml", str(caught.exception))
        self.assertIsInstance(caught.exception, ValueError)

    def test_unknown_key_names_the_line(self):
        with self.assertRaises(varplan.InvalidInput) as caught:
            varplan.plan(one_link([0.0], no_such_key=1))
        self.assertIn("varplan.Problem:", str(caught.exception))
        self.assertIn("no_such_key", str(caught.exception))

    def test_start_in_collision(self):
        problem = one_link([0.0])
        with self.assertRaises(varplan.InvalidInput):
            varplan.plan(varplan.Problem(robot=problem.document["robot"], world={"polygons": [
                [[2, -3], [4, -3], [4, 3], [2, 3]]]}, start=[0.0], goal=[90.0]))

    def test_wrong_joint_count_and_bad_set(self):
        with self.assertRaises(varplan.InvalidInput):
            varplan.distance(one_link([0.0]), [0.0, 1.0])
        with self.assertRaises(varplan.InvalidInput) as caught:
            varplan.plan(PLANAR, set={"variational.max_iterations": "many"})
        self.assertIn("--set variational.max_iterations=many", str(caught.exception))

    def test_not_a_problem(self):
        with self.assertRaises(TypeError):
            varplan.plan(42)


class PlannerTest(unittest.TestCase):
    def test_queries_equal_fresh_plans(self):
        planner = varplan.Planner(PLANAR)
        self.assertEqual(planner.dof, 6)
        start = [45.7, -37.8, 39.4, -34.2, 35.8, 22.6]
        for goal in ([-81.7, -21.6, -21.2, 17.4, 14.0, 36.7], [60.0, -30.0, 20.0, -20.0, 10.0, 0.0]):
            from_planner = planner.plan(start, goal)
            fresh = varplan.plan(PLANAR, set={"goal": goal})
            self.assertEqual(without_times(from_planner.json), without_times(fresh.json))
            self.assertEqual(from_planner.path[-1].tolist(), goal)

    def test_a_query_in_collision_raises(self):
        planner = varplan.Planner(one_link([0.0]))
        with self.assertRaises(varplan.InvalidInput):
            planner.plan([0.0], [0.0, 1.0])


def planned_in_two_threads(runs):
    """The documents (without times) of two (problem, set) runs planned on two threads at once."""
    parallel = [None, None]

    def run(k):
        parallel[k] = without_times(varplan.plan(runs[k][0], set=runs[k][1]).json)

    threads = [threading.Thread(target=run, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return parallel


class ThreadTest(unittest.TestCase):
    def test_two_threads_give_the_sequential_results(self):
        runs = [(PLANAR, None), ("problems/planar/eight_link_three_obstacles.yaml", None)]
        sequential = [without_times(varplan.plan(p, set=o).json) for p, o in runs]
        self.assertEqual(planned_in_two_threads(runs), sequential)

    def test_ompl_runs_side_by_side_draw_their_own_numbers(self):
        # Seconds-long RRTConnect searches on two threads at once, side by side (no lock over
        # the search): each run must find the path it finds alone, whatever runs beside it.
        runs = [("problems/spatial/seven_dof_shelf.yaml", {"seed_planner.rng_seed": s}) for s in (3, 4)]
        sequential = [without_times(varplan.plan(p, set=o).json) for p, o in runs]
        self.assertEqual(planned_in_two_threads(runs), sequential)
        self.assertNotEqual(sequential[0]["seed_path"], sequential[1]["seed_path"])


class ViewTest(unittest.TestCase):
    def test_result_view_writes_one_offline_page(self):
        viewer = os.path.join(os.environ["PYTHONPATH"].split(":")[0], "..", "share", "varplan", "viewer")
        if not os.path.exists(os.path.join(viewer, "viewer.js")):
            self.skipTest("the viewer is not built (no npm at configure time)")
        problem = one_link([0.0])
        result = varplan.plan(problem)
        with tempfile.TemporaryDirectory() as folder:
            page = os.path.join(folder, "view.html")
            self.assertEqual(result.view(page), page)
            with open(page) as f:
                html = f.read()
        self.assertIn('id="varplan-data"', html)
        self.assertNotRegex(html, r"<script[^>]+src=|<link[^>]+href=")
        data = html.split('<script id="varplan-data" type="application/json">')[1].split("</script>")[0]
        frames = json.loads(data)["frames"]
        self.assertEqual(frames[0], [0.0])
        self.assertAlmostEqual(frames[-1][0], np.radians(120.0), places=12)

    def test_a_result_without_a_path_is_refused(self):
        planner_result = varplan.Result(json.dumps({"status": "no_seed", "dof": 1, "path": []}), one_link([0.0]))
        with tempfile.TemporaryDirectory() as folder:
            with self.assertRaises(varplan.InvalidInput):
                planner_result.view(os.path.join(folder, "view.html"))


class QueryTest(unittest.TestCase):
    def test_check_and_plugins(self):
        report = varplan.check(PLANAR)
        self.assertTrue(report["ok"])
        self.assertEqual(report["dof"], 6)
        self.assertAlmostEqual(report["start"]["clearance"], varplan.distance(
            PLANAR, [45.7, -37.8, 39.4, -34.2, 35.8, 22.6]).distance, places=12)
        names = {(p["kind"], p["name"]) for p in varplan.plugins()}
        self.assertIn(("robot", "planar_chain"), names)
        self.assertIn(("solver", "kinsol"), names)

    def test_check_path_finds_a_colliding_path(self):
        problem = one_link([0.0])
        audit = varplan.check_path(problem, [[0.0], [120.0]])  # the square is out of reach: free
        self.assertTrue(audit["free"])
        # A square around (5, 5), which the link's centre line crosses at 45 degrees.
        blocked = varplan.Problem(robot=problem.document["robot"], world={"polygons": [
            [[4, 4], [6, 4], [6, 6], [4, 6]]]}, start=[-30.0], goal=[120.0])
        audit = varplan.check_path(blocked, [[-30.0], [120.0]])
        self.assertFalse(audit["free"])
        self.assertLessEqual(audit["sampled"], 0.0)

if __name__ == "__main__":
    unittest.main()
