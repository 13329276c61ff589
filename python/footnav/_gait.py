"""footnav.gait: a recording's strides and their bout and walk summaries, as `footnav gait`
computes them."""

import os

from . import _core
from ._track_one import _with_stated_range

try:
    import pandas as pd
except ImportError:  # pandas is optional: the strides are then a dict of arrays
    pd = None

# The reader's options (footnav.read), for a recording given by its path.
_READ_OPTIONS = ("format", "sensor", "columns", "accel_unit", "gyro_unit", "mag_unit", "rate_hz", "time_scale")


def gait(recording, accel=None, gyro=None, mag=None, method=_core.DEFAULT_METHOD, *, check_finite=True,
         as_frame=False, format=None, sensor=None, columns=None, accel_unit=None, gyro_unit=None,
         mag_unit=None, rate_hz=None, time_scale=None, **settings):
    """Every stride's gait events and parameters, with the mean, SD and CV of each per walking
    bout and over the whole walk: what `footnav gait --csv/--json` writes.

    recording: the path of a recording (read as footnav.read reads it, with the reader options
    format, sensor, columns, accel_unit, gyro_unit, mag_unit, rate_hz and time_scale), a
    footnav.Recording, or the array t (N,) s, given with accel (N, 3) m/s^2, gyro (N, 3) rad/s
    and mag (N, 3) uT or None as for footnav.track.
    method, check_finite and the settings keywords (use_magnetometer, smooth, mag_calibration,
    the method's fields) are those of footnav.track.

    Returns a dict: one (K,) numpy array per column of the strides CSV, in its order (stride,
    bout, t_ms_s, t_tc_s, t_ic_s, ms_sample, tc_sample, ic_sample, stride_time_s, ...,
    pitch_tc_rad, turn_pivot; int64 counts, sample indices and turn_pivot, float64 SI values
    with NaN where a stride has no value); "bouts", a list of {"bout", "strides", "turn_pivots", "t_start_s", "t_end_s",
    "parameters": {name: {"n", "mean", "sd", "cv"}}}; "walk", the same over the whole walk (None
    without strides). With as_frame=True (needs pandas): a DataFrame of the
    strides, the same columns, with frame.attrs["bouts"] and frame.attrs["walk"].
    """
    if as_frame and pd is None:
        raise ValueError("as_frame=True needs pandas (Debian: python3-pandas)")
    given = {k: v for k, v in zip(_READ_OPTIONS, (format, sensor, columns, accel_unit, gyro_unit, mag_unit,
                                                 rate_hz, time_scale)) if v is not None}
    if isinstance(recording, (str, os.PathLike)):
        if accel is not None or gyro is not None or mag is not None:
            raise ValueError("gait: a recording path comes without accel, gyro and mag arrays")
        opts = dict(given)
        rec = _core.read(os.fspath(recording), opts.pop("format", "auto"), opts.pop("sensor", None), **opts)
        t, accel, gyro, mag = rec.t, rec.accel, rec.gyro, rec.mag
        settings = _with_stated_range(settings, rec)
    elif given:
        raise ValueError(f"gait: {', '.join(given)} apply to a recording path, not to arrays")
    elif isinstance(recording, _core.Recording):
        if accel is not None or gyro is not None or mag is not None:
            raise ValueError("gait: a footnav.Recording comes without accel, gyro and mag arrays")
        t, accel, gyro, mag = recording.t, recording.accel, recording.gyro, recording.mag
        settings = _with_stated_range(settings, recording)
    else:
        if accel is None or gyro is None:
            raise ValueError("gait: expected a recording path, a footnav.Recording, or the arrays t, accel, "
                             "gyro (and mag)")
        t = recording
    out = _core._gait(t, accel, gyro, mag, method, check_finite=check_finite, **settings)
    if not as_frame:
        return out
    rest = ("bouts", "walk")
    frame = pd.DataFrame({k: v for k, v in out.items() if k not in rest})
    for k in rest:
        frame.attrs[k] = out[k]
    return frame
