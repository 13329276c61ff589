#!/usr/bin/env python3
"""What the Python batch call adds to the C++ core, on a one-hour recording.

The recording is a shared real walk repeated, end to end on one continuous clock, until it
lasts an hour (--hours). Two timings, each the median of --repeat runs:
  core:  pipeline::track alone in C++ (footnav._core._core_seconds: the arrays are converted
         to samples first, untimed);
  batch: the whole footnav.track call (array checks, conversion, tracking, result arrays).
The overhead is batch / core - 1, of the medians and of the minima (the runs least
disturbed by other work on a shared machine).

    PYTHONPATH=build/python python3 python/bench_overhead.py [--recording PATH] [--method paper]
"""

import argparse
import os
import pathlib
import statistics
import sys
import time

import numpy as np

# This folder holds the package's sources without the compiled part: import the built one.
_HERE = pathlib.Path(__file__).resolve().parent
sys.path = [p for p in sys.path if pathlib.Path(p or ".").resolve() != _HERE]
import footnav  # noqa: E402
from footnav import _core  # noqa: E402


def one_hour(rec, hours):
    """rec's samples repeated until they span `hours`, time continuous (one nominal period between copies)."""
    dt = float(np.median(np.diff(rec.t)))
    span = float(rec.t[-1] - rec.t[0]) + dt
    copies = int(np.ceil(hours * 3600.0 / span))
    t = np.concatenate([rec.t - rec.t[0] + k * span for k in range(copies)])
    accel = np.tile(rec.accel, (copies, 1))
    gyro = np.tile(rec.gyro, (copies, 1))
    mag = None if rec.mag is None else np.tile(rec.mag, (copies, 1))
    return t, accel, gyro, mag


def main():
    data = pathlib.Path(os.environ.get("FOOTNAV_DATA", _HERE.parent.parent / "shared" / "datasets"))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--recording", default=str(data / "xio-gait-tracking" / "long_walk.csv"))
    ap.add_argument("--method", default="paper", choices=footnav.METHODS)
    ap.add_argument("--hours", type=float, default=1.0)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()

    rec = footnav.read(args.recording)
    t, accel, gyro, mag = one_hour(rec, args.hours)
    print(f"{args.recording}: {len(rec)} samples repeated to {len(t)} samples, "
          f"{(t[-1] - t[0]) / 3600:.3f} h, method {args.method}, mag {'yes' if mag is not None else 'no'}")

    core, batch = [], []
    for _ in range(args.repeat):
        core.append(_core._core_seconds(t, accel, gyro, mag, args.method))
        start = time.perf_counter()
        res = footnav.track(t, accel, gyro, mag, method=args.method)
        batch.append(time.perf_counter() - start)
    c, b = statistics.median(core), statistics.median(batch)
    print(f"core  (C++ pipeline::track): median {c:.3f} s  min {min(core):.3f} s  (runs {', '.join(f'{x:.3f}' for x in core)})")
    print(f"batch (footnav.track):       median {b:.3f} s  min {min(batch):.3f} s  (runs {', '.join(f'{x:.3f}' for x in batch)})")
    # On a shared machine the minimum is the run least disturbed by other work.
    print(f"overhead {100 * (b / c - 1):+.1f} % (medians), {100 * (min(batch) / min(core) - 1):+.1f} % (minima)"
          f"  ({res.summary['steps']} steps)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
