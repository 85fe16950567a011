#!/usr/bin/env bash
# Fake planner: tries to take 8 GiB of memory; under ulimit -v it fails.
python3 -c "x = bytearray(8 * 1024 ** 3); print(len(x))"
