"""footnav: a shoe-mounted IMU's signals to a 3D walking trajectory, with the C++ core's speed.

Units are SI throughout: s, m, m/s, m/s^2, rad, rad/s, and uT for the magnetic field. The world
frame is ENU (z up, origin at the first sample); quaternions are Hamilton, w first, and map the
body frame to the world (q_b_to_w); the accelerometer reads specific force (+g up at rest).

    rec = footnav.read("walk.csv")
    res = footnav.track(rec.t, rec.accel, rec.gyro, rec.mag, method="eskf")
    res.position          # (N, 3) m, ENU
    res.steps["p_end_w"]  # (K, 3) m, where each step ended
    g = footnav.gait("walk.csv", method="eskf")
    g["stride_length_m"], g["walk"]["parameters"]["stride_time_s"]["mean"]  # m; s

    pair = footnav.track_pair("left.txt", "right.txt")  # both feet of one walker, fused
    pair.steps["stride_width_m"], pair.left.position, pair.body["p_w"]  # m

    strides, summaries, _ = footnav.cohort("manifest.json")  # many recordings, with Dask
"""

from ._core import (
    DEFAULT_METHOD,
    FORMATS,
    METHODS,
    STEP_DTYPE,
    PairResult,
    Recording,
    Tracker,
    TrackResult,
    default_settings,
    evaluate,
    method_descriptions,
    methods,
    read,
    track,
)
from ._cohort import Cohort, cohort
from ._gait import gait
from ._pair import track_pair

__all__ = [
    "Cohort",
    "DEFAULT_METHOD",
    "FORMATS",
    "METHODS",
    "STEP_DTYPE",
    "PairResult",
    "Recording",
    "Tracker",
    "TrackResult",
    "cohort",
    "default_settings",
    "evaluate",
    "gait",
    "method_descriptions",
    "methods",
    "read",
    "track",
    "track_pair",
]
