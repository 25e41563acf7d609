#!/usr/bin/env python3
"""varplan bench --shard K/N and --merge: three shards run every run once, their merged rows
equal one whole run's (but for times, memory and host), the merged summary of the whole run's
rows is that run's summary byte for byte, and a run given twice or a bad shard is refused.

    bench_shards_test.py VARPLAN PROBLEM... (from any folder; files go to a temporary one)
"""

import json
import os
import subprocess
import sys
import tempfile

varplan, problems = sys.argv[1], sys.argv[2:]
ARGS = problems + ["--pipelines", "default,paper", "--seeds", "2", "--quiet"]


def run(*extra, expect=0):
    done = subprocess.run([varplan, "bench", *extra], capture_output=True, text=True)
    if done.returncode != expect:
        sys.exit("FAIL: varplan bench %s exited %d, not %d: %s" % (" ".join(extra), done.returncode, expect,
                                                                  done.stderr))
    return done


def rows(path):
    with open(path) as f:
        return [json.loads(line) for line in f]


def comparable(row):
    return {k: v for k, v in row.items() if not k.endswith("_s") and k not in ("host", "max_rss_mb")}


with tempfile.TemporaryDirectory() as d:
    p = lambda name: os.path.join(d, name)  # noqa: E731
    total = int(run(*ARGS, "--count").stdout)
    if total != len(problems) * 2 * 2:
        sys.exit("FAIL: --count says %d runs" % total)
    run(*ARGS, "--rows", p("all.jsonl"), "--summary", p("all.md"))
    for k in (1, 2, 3):
        run(*ARGS, "--shard", "%d/3" % k, "--rows", p("s%d.jsonl" % k))
    sizes = [len(rows(p("s%d.jsonl" % k))) for k in (1, 2, 3)]
    run("--merge", p("s3.jsonl"), p("s1.jsonl"), p("s2.jsonl"), "--rows", p("merged.jsonl"), "--quiet")
    whole, merged = rows(p("all.jsonl")), rows(p("merged.jsonl"))
    if [r["run"] for r in whole] != list(range(total)) or [r["run"] for r in merged] != list(range(total)):
        sys.exit("FAIL: the runs are not 0..%d once each" % (total - 1))
    if [comparable(r) for r in whole] != [comparable(r) for r in merged]:
        sys.exit("FAIL: the merged shards' rows differ from the whole run's")
    run("--merge", p("all.jsonl"), "--summary", p("again.md"))
    if open(p("all.md")).read() != open(p("again.md")).read():
        sys.exit("FAIL: the summary of the merged rows differs from the run's own")
    twice = run("--merge", p("s1.jsonl"), p("s1.jsonl"), expect=2)
    if "appears twice" not in twice.stderr or "s1.jsonl:1" not in twice.stderr:
        sys.exit("FAIL: a run given twice is not named: " + twice.stderr)
    for bad in ("0/3", "4/3", "1/0", "x", "2/3/4"):
        run(*ARGS, "--shard", bad, expect=2)
    print("ok: %d runs in shards of %s, merged equal to the whole run" % (total, sizes))
