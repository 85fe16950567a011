#!/usr/bin/env bash
# Fake planner: prints transcript.txt (beside this script) and ends, as OPTIC does when it finishes.
here="$(cd "$(dirname "$0")" && pwd)"
cat "$here/transcript.txt"
