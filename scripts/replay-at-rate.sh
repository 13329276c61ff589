#!/usr/bin/env bash
# Writes a recording's lines to standard output at the pace of its own clock, as the device
# sent them: for `footnav stream -`. Raw counts (t_us, microseconds) or footnav CSV (t_s).
# Usage: scripts/replay-at-rate.sh RECORDING [SPEED]   (SPEED 2 = twice as fast)
# Each line waits until its time has come on the wall clock (not a sleep per line), so the
# pace does not drift however long the recording is.
set -euo pipefail
file=${1:?recording file}
speed=${2:-1}
exec python3 -u -c '
import sys, time
path, speed = sys.argv[1], float(sys.argv[2])
scale = None  # s per unit of the first field: from the header, else raw counts (us)
start_wall = start_t = None
with open(path) as f:
    for line in f:
        first = line.split(",", 1)[0].strip()
        if scale is None and first in ("t_us", "t_s"):
            scale = 1e-6 if first == "t_us" else 1.0
        try:
            t = float(first) * (1e-6 if scale is None else scale)
        except ValueError:
            t = None
        if t is not None:
            if start_wall is None:
                start_wall, start_t = time.monotonic(), t
            wait = start_wall + (t - start_t) / speed - time.monotonic()
            if wait > 0:
                time.sleep(wait)
        sys.stdout.write(line)
        sys.stdout.flush()
' "$file" "$speed"
