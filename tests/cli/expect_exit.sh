#!/usr/bin/env bash
# expect_exit.sh CODE PATTERN COMMAND...: passes when COMMAND exits with CODE and its
# stderr matches the extended regular expression PATTERN.
set -u
code=$1
pattern=$2
shift 2
stderr=$("$@" 2>&1 >/dev/null)
rc=$?
if [ "$rc" -ne "$code" ]; then
  echo "expected exit code $code, got $rc; stderr: $stderr"
  exit 1
fi
if ! grep -qE -- "$pattern" <<<"$stderr"; then
  echo "stderr does not match /$pattern/: $stderr"
  exit 1
fi
echo "ok: exit $rc, $stderr"
