"""varplan bench on a Dask cluster: every (problem, pipeline, seed) run a task.

    python3 -m varplan.bench PROBLEMS... [--pipelines default,paper] [--seeds N]
        [--scheduler tcp://HOST:PORT | --workers K] --rows OUT.jsonl [--summary OUT.md]

Each task runs `varplan bench ... --shard I/N` for exactly one run, as a child process of the
worker (a crash costs that run, which Dask then retries), and returns its row; rows are
written to --rows as they arrive, each run's once. They equal the rows of one local
`varplan bench` with the same arguments but for the times and the host. Problem files are
read from a shared path: every worker must see the client's working directory at the same
path (docs/scale-out.md). Without --scheduler the runs go to a local cluster of --workers
processes.
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time


def varplan_executable():
    """The CLI installed with this package (VARPLAN_CLI overrides it)."""
    if os.environ.get("VARPLAN_CLI"):
        return os.environ["VARPLAN_CLI"]
    from . import _varplan

    return _varplan.cli_path()


def run_one(varplan, folder, arguments, index, total):
    """One run, on a worker: `varplan bench --shard index+1/total` in a child process; its row."""
    with tempfile.TemporaryDirectory(prefix="varplan-dask-") as scratch:
        rows = os.path.join(scratch, "rows.jsonl")
        command = [varplan, "bench", *arguments, "--shard", "%d/%d" % (index + 1, total), "--rows", rows,
                   "--quiet"]
        done = subprocess.run(command, cwd=folder, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if done.returncode != 0:
            raise RuntimeError("varplan bench exited %d: %s" % (done.returncode, done.stderr.strip()))
        with open(rows) as f:
            lines = [line for line in f if line.strip()]
        if len(lines) != 1:
            raise RuntimeError("run %d of %d gave %d rows, not 1" % (index, total, len(lines)))
        return json.loads(lines[0])


def bench_arguments(args):
    """The `varplan bench` arguments every run shares (all but --shard, --rows, --summary)."""
    out = list(args.problems)
    if args.pipelines:
        out += ["--pipelines", args.pipelines]
    for custom in args.pipeline or []:
        out += ["--pipeline", custom]
    out += ["--seeds", str(args.seeds)]
    for option in ("backend", "audit_backend", "time_limit", "run_timeout"):
        value = getattr(args, option)
        if value is not None:
            out += ["--" + option.replace("_", "-"), str(value)]
    for override in args.set or []:
        out += ["--set", override]
    if args.trajectory:
        out.append("--trajectory")
    return out


def count_runs(varplan, arguments):
    """How many runs the arguments make, as varplan counts them (and validates them)."""
    done = subprocess.run([varplan, "bench", *arguments, "--count"], capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(done.stderr.strip() or "varplan bench --count failed")
    return int(done.stdout.strip())


class Progress:
    """A bar on stderr when it is a terminal; nothing otherwise."""

    def __init__(self, total, quiet):
        self.total, self.done, self.started = total, 0, time.monotonic()
        self.active = not quiet and sys.stderr.isatty()

    def step(self):
        self.done += 1
        if not self.active:
            return
        width = 30
        filled = width * self.done // max(1, self.total)
        elapsed = time.monotonic() - self.started
        left = elapsed / self.done * (self.total - self.done)
        sys.stderr.write("\r\033[Kbench [%s%s] %d/%d, %.0f s left" % ("#" * filled, "." * (width - filled),
                                                                      self.done, self.total, left))
        sys.stderr.flush()

    def close(self):
        if self.active:
            sys.stderr.write("\r\033[K")


def make_client(args):
    from distributed import Client, LocalCluster

    if args.scheduler:
        return Client(args.scheduler), None
    cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=None)
    return Client(cluster), cluster


def run_on_cluster(args, varplan, arguments, total):
    """Every run as a task; rows written as they arrive. Returns the rows' count."""
    from distributed import as_completed

    client, cluster = make_client(args)
    progress = Progress(total, args.quiet)
    folder = os.getcwd()
    written = 0
    try:
        futures = [client.submit(run_one, varplan, folder, arguments, k, total, pure=False) for k in range(total)]
        with open(args.rows, "w") as rows:
            for future in as_completed(futures):
                rows.write(json.dumps(future.result()) + "\n")
                rows.flush()
                written += 1
                progress.step()
    finally:
        progress.close()
        client.close()
        if cluster is not None:
            cluster.close()
    return written


def parse(argv):
    parser = argparse.ArgumentParser(prog="python3 -m varplan.bench", description=__doc__.splitlines()[0])
    parser.add_argument("problems", nargs="+", help="problem YAML files (on a path every worker sees)")
    parser.add_argument("--pipelines", help="built-in pipelines, comma-separated (varplan bench --list)")
    parser.add_argument("--pipeline", action="append", help="a custom pipeline NAME=key=value;key=value")
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--backend")
    parser.add_argument("--audit-backend")
    parser.add_argument("--time-limit", type=float)
    parser.add_argument("--run-timeout", type=float)
    parser.add_argument("--set", action="append", help="override a problem key in every run")
    parser.add_argument("--trajectory", action="store_true")
    parser.add_argument("--scheduler", help="tcp://HOST:PORT of a running Dask scheduler")
    parser.add_argument("--workers", type=int, default=2, help="local cluster size without --scheduler")
    parser.add_argument("--rows", required=True, help="one JSON line per run, written as runs finish")
    parser.add_argument("--summary", help="also write the Markdown summary (varplan bench --merge) here")
    parser.add_argument("--quiet", action="store_true")
    return parser.parse_args(argv)


def main(argv=None):
    args = parse(argv)
    varplan = varplan_executable()
    arguments = bench_arguments(args)
    total = count_runs(varplan, arguments)
    started = time.monotonic()
    written = run_on_cluster(args, varplan, arguments, total)
    merge = [varplan, "bench", "--merge", args.rows] + (["--summary", args.summary] if args.summary else [])
    subprocess.run(merge, check=True, stdout=subprocess.DEVNULL if args.quiet else None)
    if not args.quiet:
        print("%d runs in %.1f s" % (written, time.monotonic() - started), file=sys.stderr)


if __name__ == "__main__":
    main()
