#!/usr/bin/env bash
# Fake planner that is slow to end: ignores SIGTERM (so that it lives out the grace before the
# SIGKILL), prints transcript.txt, then never ends by itself. Each start appends
# "<planning> <pid> <other plannings whose planner still runs>" to starts.log beside the script;
# the planning is the problem's name without its -interrupting or -non-interrupting.
trap '' TERM
here="$(cd "$(dirname "$0")" && pwd)"
planning="?"
for a in "$@"; do
  if [ -f "$a" ]; then
    name="$(grep -o '(problem [^)]*)' "$a" | head -n 1)"
    if [ -n "$name" ]; then
      planning="${name#(problem }" && planning="${planning%)}"
      planning="${planning%-interrupting}" && planning="${planning%-non}"
    fi
  fi
done
alive=""
if [ -f "$here/starts.log" ]; then
  while read -r other pid _; do
    [ "$other" = "$planning" ] && continue
    stat="$(cat "/proc/$pid/stat" 2>/dev/null)"
    if [ -n "$stat" ]; then
      set -- ${stat##*) }
      [ "$1" != "Z" ] && [ "$1" != "X" ] && alive="$alive,$other"
    fi
  done < "$here/starts.log"
fi
printf '%s %s %s\n' "$planning" "$$" "${alive#,}" >> "$here/starts.log"
cat "$here/transcript.txt"
while true; do sleep 0.2; done
