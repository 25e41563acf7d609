"""python3 -m varplan.bench on a real Dask cluster on 127.0.0.1: a scheduler and two workers,
one of them killed while it runs a task; every row must arrive once and equal the rows of a
local `varplan bench` of the same runs, apart from times and host.

Run by CTest from the repository's root with PYTHONPATH at the build's python folder and
VARPLAN_CLI the build's varplan. Exits 77 (skipped) when Debian's python3-distributed is absent.
"""

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import unittest

try:
    import distributed  # noqa: F401
except ImportError:
    print("SKIP: python3-distributed is not installed")
    sys.exit(77)

PROBLEMS = ["problems/planar/six_link_five_obstacles.yaml", "problems/planar/eight_link_five_obstacles.yaml",
            "problems/planar/ten_link_four_obstacles.yaml", "problems/planar/twelve_link_four_obstacles.yaml"]
ARGUMENTS = PROBLEMS + ["--pipelines", "default,paper", "--seeds", "2"]
VARPLAN = os.environ["VARPLAN_CLI"]
MEASUREMENTS = ("host", "max_rss_mb")  # and every *_s field: they differ between any two runs


def comparable(row):
    return {k: v for k, v in row.items() if not k.endswith("_s") and k not in MEASUREMENTS}


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def dask_command(*words):
    dask = shutil.which("dask")
    return [dask, *words] if dask else [sys.executable, "-m", "distributed.cli.dask_" + words[0], *words[1:]]


def children(pid):
    """The varplan processes whose parent is pid (the runs a worker has in hand)."""
    out = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open("/proc/%s/stat" % entry) as f:
                    if int(f.read().rsplit(")", 1)[1].split()[1]) != pid:
                        continue
                with open("/proc/%s/cmdline" % entry, "rb") as f:
                    if b"varplan" in f.read():
                        out.append(int(entry))
            except (OSError, IndexError, ValueError):
                pass
    return out


def wait_for(condition, seconds, what):
    deadline = time.monotonic() + seconds
    while not condition():
        if time.monotonic() > deadline:
            raise AssertionError("timed out waiting for " + what)
        time.sleep(0.05)


class DaskBenchTest(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="varplan-dask-test-")
        self.processes = []
        self.logs = []
        self.address = "tcp://127.0.0.1:%d" % free_port()
        port = self.address.rsplit(":", 1)[1]
        self.start(dask_command("scheduler", "--host", "127.0.0.1", "--port", port, "--dashboard-address", ":0"))
        self.workers = [self.start(dask_command("worker", self.address, "--nthreads", "1", "--no-nanny",
                                                "--name", "w%d" % k, "--dashboard-address", ":0",
                                                "--local-directory", self.folder))
                        for k in range(2)]

    def start(self, command):
        log = open(os.path.join(self.folder, "%d.log" % len(self.processes)), "w")
        self.logs.append(log)
        process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT)
        self.processes.append(process)
        return process

    def tearDown(self):
        for process in self.processes:
            if process.poll() is None:
                process.kill()
            process.wait()
        for log in self.logs:
            log.close()
        shutil.rmtree(self.folder, ignore_errors=True)

    def local_rows(self):
        rows = os.path.join(self.folder, "local.jsonl")
        subprocess.run([VARPLAN, "bench", *ARGUMENTS, "--rows", rows, "--quiet"], check=True,
                       stdout=subprocess.DEVNULL)
        with open(rows) as f:
            return [json.loads(line) for line in f]

    def test_every_row_once_after_a_worker_is_killed_mid_run(self):
        rows_file = os.path.join(self.folder, "dask.jsonl")
        client = subprocess.Popen([sys.executable, "-m", "varplan.bench", *ARGUMENTS, "--scheduler", self.address,
                                   "--rows", rows_file, "--quiet"])
        self.processes.append(client)
        victim = self.workers[0]
        # Killed while a run is its child: that run is lost with it and must be run elsewhere.
        wait_for(lambda: children(victim.pid) or client.poll() is not None, 120, "a run on worker w0")
        self.assertIsNone(client.poll(), "the bench finished before a worker could be killed")
        victim.send_signal(signal.SIGKILL)
        self.assertEqual(client.wait(timeout=600), 0)
        with open(rows_file) as f:
            rows = [json.loads(line) for line in f]
        runs = sorted(row["run"] for row in rows)
        self.assertEqual(runs, list(range(len(PROBLEMS) * 2 * 2)))  # each run exactly once
        by_run = {row["run"]: comparable(row) for row in rows}
        local = self.local_rows()
        self.assertEqual([by_run[row["run"]] for row in local], [comparable(row) for row in local])


if __name__ == "__main__":
    unittest.main()
