#!/usr/bin/env bash
# Runs a command and passes only when it exits with the expected code: the CLI tests' way of pinning
# an exit code (0 ok, 1 a check failed, 2 bad input, 3 a blow-up), which CTest's WILL_FAIL cannot.
# Usage: ctest/expect-exit.sh CODE COMMAND [ARGS...]   (the command's output passes through)
set -uo pipefail
if (($# < 2)); then
  echo "usage: $0 CODE COMMAND [ARGS...]" >&2
  exit 2
fi
expected=$1
shift
"$@"
rc=$?
if ((rc != expected)); then
  echo "expect-exit: '$*' exited with $rc, expected $expected" >&2
  exit 1
fi
exit 0
