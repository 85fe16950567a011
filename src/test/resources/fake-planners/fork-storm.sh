#!/usr/bin/env bash
# Fake planner: prints transcript.txt, then starts a long-lived child every few milliseconds
# until it is ended, each child's pid going to pids beside this script. A child forked between
# a look at the process tree and the signal to its parent is missed by tree tracking alone.
here="$(cd "$(dirname "$0")" && pwd)"
cat "$here/transcript.txt"
while true; do
  sleep 30 &
  echo $! >> "$here/pids"
  sleep 0.005
done
