#!/usr/bin/env bash
# Fake planner: starts a child that ignores SIGTERM and would outlive it, prints
# transcript.txt, then waits for ever. The child's pid goes to pids beside this script.
here="$(cd "$(dirname "$0")" && pwd)"
( trap '' TERM; while true; do sleep 0.2; done ) &
echo $! > "$here/pids"
cat "$here/transcript.txt"
while true; do sleep 0.2; done
