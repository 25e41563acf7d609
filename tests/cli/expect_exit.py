#!/usr/bin/env python3
"""expect_exit.py CODE PATTERN COMMAND...: passes when COMMAND exits with CODE, its stderr
matches the extended regular expression PATTERN, and it stayed within the bounds bad input
must keep to: VARPLAN_EXPECT_SECONDS of wall time (default 30) and VARPLAN_EXPECT_MB of peak
resident memory (default 512; the sanitizer build raises both)."""
import os
import re
import resource
import subprocess
import sys


def main() -> int:
    code, pattern, command = int(sys.argv[1]), sys.argv[2], sys.argv[3:]
    seconds = float(os.environ.get("VARPLAN_EXPECT_SECONDS", "30"))
    megabytes = float(os.environ.get("VARPLAN_EXPECT_MB", "512"))
    try:
        run = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, timeout=seconds)
    except subprocess.TimeoutExpired:
        print(f"still running after {seconds:g} s: killed")
        return 1
    stderr = run.stderr.decode("utf-8", "replace")
    peak_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.0
    if run.returncode != code:
        print(f"expected exit code {code}, got {run.returncode}; stderr: {stderr}")
        return 1
    if not re.search(pattern, stderr):
        print(f"stderr does not match /{pattern}/: {stderr}")
        return 1
    if peak_mb > megabytes:
        print(f"peak memory {peak_mb:.0f} MB is over {megabytes:g} MB; stderr: {stderr}")
        return 1
    print(f"ok: exit {run.returncode}, {peak_mb:.0f} MB, {stderr.strip()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
