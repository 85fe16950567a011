#!/usr/bin/env bash
# Fake planner: prints transcript.txt (beside this script) one line every 20 ms, then keeps
# "searching" for ever, as OPTIC does when it looks for a better plan.
here="$(cd "$(dirname "$0")" && pwd)"
while IFS= read -r line; do
  printf '%s\n' "$line"
  sleep 0.02
done < "$here/transcript.txt"
while true; do sleep 1; done
