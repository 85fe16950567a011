#!/usr/bin/env bash
# The thesis' planner wrapper (7.3.3), generalised: limits the planner's CPU time (seconds)
# and virtual memory (KiB) with ulimit, then replaces itself with the planner.
#   solve.sh CPU_SECONDS MEMORY_KIB PLANNER [ARGUMENTS...]
# e.g. solve.sh 15 4000000 /opt/optic/optic-clp domain.pddl problem.pddl
# ulimit -t counts CPU, not wall-clock time: the caller also enforces a wall-clock deadline.
set -eu
if [ "$#" -lt 3 ]; then
  echo "usage: solve.sh CPU_SECONDS MEMORY_KIB PLANNER [ARGUMENTS...]" >&2
  exit 64
fi
cpu="$1"; mem="$2"; shift 2
ulimit -t "$cpu"
ulimit -v "$mem"
exec "$@"
