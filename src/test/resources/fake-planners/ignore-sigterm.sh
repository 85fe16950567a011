#!/usr/bin/env bash
# Fake planner: ignores SIGTERM, prints transcript.txt, then never ends by itself.
trap '' TERM
here="$(cd "$(dirname "$0")" && pwd)"
cat "$here/transcript.txt"
echo $$ > "$here/pids"
while true; do sleep 0.2; done
