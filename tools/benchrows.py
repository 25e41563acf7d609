"""Rows of `varplan bench`, for the formatters in tools/ (seed-benchmark.py,
optimizer-benchmark.py, beyond-paper-benchmark.py, spatial-benchmark.py, reproduce-paper).

Each formatter either runs `varplan bench` (one child process per run, every path audited)
and formats its rows, or formats rows written earlier (--from-rows), so that every table in
docs/ comes from rows anyone can rerun and keep.
"""
import json
import os
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_VARPLAN = os.path.join(ROOT, "build/release/bin/varplan")


def run_bench(varplan, problems, pipelines=(), custom=(), seeds=1, extra=(), rows_out=None):
    """Runs `varplan bench` and returns its rows (also kept in rows_out when given).

    pipelines: built-in names; custom: (name, [key=value, ...]) pairs; extra: more bench
    arguments (--set ..., --backend ..., --audit-backend ..., --time-limit ...)."""
    rows_file = rows_out or tempfile.mktemp(prefix="varplan-rows-", suffix=".jsonl")
    cmd = [varplan, "bench", *problems, "--seeds", str(seeds), "--quiet", "--rows", rows_file,
           "--pipelines", ",".join(pipelines)]
    for name, sets in custom:
        cmd += ["--pipeline", f"{name}={';'.join(sets)}"]
    cmd += list(extra)
    done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        sys.exit(f"varplan bench failed ({done.returncode}): {done.stderr.strip()}")
    rows = read_rows(rows_file)
    if rows_out is None:
        os.remove(rows_file)
    return rows


def read_rows(*files):
    rows = []
    for name in files:
        with open(name) as f:
            rows += [json.loads(line) for line in f if line.strip()]
    return rows


def select(rows, **match):
    return [r for r in rows if all(r.get(k) == v for k, v in match.items())]


def values(rows, key, success_only=True):
    return [r[key] for r in rows if r.get(key) is not None and (not success_only or r["status"] == "success")]


def spread(vals, digits):
    """median (min-max), or '-' for no values."""
    if not vals:
        return "-"
    return f"{statistics.median(vals):.{digits}f} ({min(vals):.{digits}f}-{max(vals):.{digits}f})"


def median(vals, digits):
    return f"{statistics.median(vals):.{digits}f}" if vals else "-"


def successes(rows):
    return f"{sum(r['status'] == 'success' for r in rows)}/{len(rows)}"


def stem(path):
    return os.path.basename(path).removesuffix(".yaml")
