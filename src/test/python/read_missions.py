"""Reads QGC WPL 110 mission files with pymavlink's MAVWPLoader and prints what it read as JSON.

Usage: read_missions.py FILE...  -> one JSON object {"FILE": [item, ...], ...} on stdout, where each
item holds the fields of the MAVLink MISSION_ITEM pymavlink made of the line. Exit 2 when a file is
refused (the message names it), 3 when pymavlink is missing.
"""
import json
import sys

try:
    from pymavlink import mavwp
except ImportError as e:  # the Java test skips on exit 3
    print("pymavlink is not installed: %s" % e, file=sys.stderr)
    sys.exit(3)


def main(paths):
    out = {}
    for path in paths:
        loader = mavwp.MAVWPLoader()
        try:
            n = loader.load(path)
        except Exception as e:  # MAVWPError or a malformed number
            print("%s: %s" % (path, e), file=sys.stderr)
            return 2
        items = []
        for i in range(n):
            w = loader.wp(i)
            items.append({"seq": w.seq, "frame": w.frame, "command": w.command, "current": w.current,
                          "autocontinue": w.autocontinue, "params": [w.param1, w.param2, w.param3, w.param4],
                          "x": w.x, "y": w.y, "z": w.z})
        out[path] = items
    json.dump(out, sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
