#!/usr/bin/env bash
# Fake planner: starts a long-lived child, prints transcript.txt and ends at once, before a
# look at its process tree can see the child. The child's pid goes to pids beside this script.
here="$(cd "$(dirname "$0")" && pwd)"
sleep 30 &
echo $! > "$here/pids"
cat "$here/transcript.txt"
