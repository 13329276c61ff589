"""footnav.track_pair: both feet of one walker tracked together, as `footnav track --left L
--right R` tracks them."""

import os
from typing import Any, Mapping, Optional, Sequence, Union

from . import _core

# A foot's recording: a path, a footnav.Recording, or (t, accel, gyro[, mag]) arrays.
FootRecording = Union[str, "os.PathLike[str]", _core.Recording, Sequence[Any]]

# The reader's options (footnav.read) but the sensor, for recordings given by their paths.
_READ_OPTIONS = ("format", "columns", "accel_unit", "gyro_unit", "mag_unit", "rate_hz", "time_scale")
CLOCKS = ("auto", "common", "gait")


def _sensors(sensor):
    """(left, right) sensor of a file with both feet: gaitmap's own two unless told."""
    if sensor is None:
        return "left_sensor", "right_sensor"
    if isinstance(sensor, str):
        return sensor, sensor
    try:
        left, right = sensor
    except (TypeError, ValueError):
        raise ValueError("track_pair: sensor is a name for both recordings or a pair (left, right)") from None
    return left, right


def _arrays(foot, recording, sensor, read_options):
    """(t, accel, gyro, mag, gyro range the file states or 0, path or None) of one foot's recording."""
    if isinstance(recording, (str, os.PathLike)):
        opts = dict(read_options)
        rec = _core.read(os.fspath(recording), opts.pop("format", "auto"), sensor, **opts)
        return rec.t, rec.accel, rec.gyro, rec.mag, rec.gyro_range_rad_s, os.fspath(recording)
    if read_options:
        raise ValueError(f"track_pair: {', '.join(read_options)} apply to recording paths, not to the {foot} "
                         "foot's arrays")
    if isinstance(recording, _core.Recording):
        return recording.t, recording.accel, recording.gyro, recording.mag, recording.gyro_range_rad_s, recording.path
    if isinstance(recording, (tuple, list)) and len(recording) in (3, 4):
        t, accel, gyro = recording[:3]
        mag = recording[3] if len(recording) == 4 else None
        return t, accel, gyro, mag, 0.0, None
    raise ValueError(f"track_pair: the {foot} foot: expected a recording path, a footnav.Recording, or a tuple "
                     "(t, accel, gyro[, mag]) of arrays as for footnav.track")


def track_pair(left: FootRecording, right: FootRecording, method: str = _core.DEFAULT_METHOD, *,
               fuse: bool = True, leg_length_m: Optional[float] = None, reach_m: Optional[float] = None,
               initial_separation_m: float = 0.2, clock: str = "auto",
               settings: Optional[Mapping[str, Any]] = None, check_finite: bool = True,
               format: Optional[str] = None, sensor: Union[None, str, Sequence[str]] = None,
               columns: Optional[str] = None, accel_unit: Optional[str] = None, gyro_unit: Optional[str] = None,
               mag_unit: Optional[str] = None, rate_hz: Optional[float] = None, time_scale: Optional[float] = None,
               **more_settings: Any) -> _core.PairResult:
    """Both feet of one walker tracked together: each foot's filter, and where the feet are
    farther apart than a step reaches, both pulled back onto it (docs/two_feet.md); what
    `footnav track --left L --right R` computes.

    left, right: each foot's recording: a path (read as footnav.read reads it, with the reader
    options format, columns, accel_unit, gyro_unit, mag_unit, rate_hz and time_scale for both),
    a footnav.Recording, or a tuple (t, accel, gyro[, mag]) of arrays as for footnav.track.
    sensor: of a file with both feet (gaitmap-csv): one name for both, or (left, right); by
    default the left reads "left_sensor" and the right "right_sensor", so the same path may be
    given for both.
    method, check_finite and the settings are those of footnav.track; settings is a dict of its
    keywords (use_magnetometer, smooth, mag_calibration, the method's fields), and they may be
    given as keywords too. Fusion needs a causal ESKF method: others (and smooth=True) need
    fuse=False, which tracks each foot alone and only puts the right into the left's world.
    leg_length_m: the walker's leg length, m (the step reach is 1.0 x it); reach_m: the step
    reach along the walking direction, m (overrides leg_length_m); without either the reach is
    learned from the strides. initial_separation_m: m, the left sensor's distance left of the
    right one at the start, and the usual one.
    clock: "common" (the right's times are on the left's clock), "gait" (the right's offset and
    drift found from the gait) or "auto": common when both recordings are one file, else gait.

    Returns a footnav.PairResult (left, right, body, separation_m, steps, clock, frame,
    constraint). Raises ValueError with the tracker's message when the pair cannot be tracked
    (a method that cannot be fused, clocks that cannot be aligned, bad arrays or settings).
    """
    if clock not in CLOCKS:
        raise ValueError(f"track_pair: clock {clock!r} is not one of {', '.join(CLOCKS)}")
    merged = dict(settings or {})
    for k, v in more_settings.items():
        if k in merged:
            raise ValueError(f"track_pair: the setting {k} is given twice (in settings and as a keyword)")
        merged[k] = v
    given = {k: v for k, v in zip(_READ_OPTIONS, (format, columns, accel_unit, gyro_unit, mag_unit, rate_hz,
                                                 time_scale)) if v is not None}
    left_sensor, right_sensor = _sensors(sensor)
    if sensor is not None and not any(isinstance(r, (str, os.PathLike)) for r in (left, right)):
        raise ValueError("track_pair: sensor applies to recording paths, not to arrays")
    *left_arrays, left_range, left_path = _arrays("left", left, left_sensor, given)
    *right_arrays, right_range, right_path = _arrays("right", right, right_sensor, given)
    if clock == "auto":
        same = left_path and right_path and _core._same_recording(left_path, right_path)
        estimate = not same
    else:
        estimate = clock == "gait"
    return _core._track_pair(*left_arrays, *right_arrays, method, check_finite=check_finite, fuse=fuse,
                             leg_length_m=leg_length_m, reach_m=reach_m,
                             initial_separation_m=initial_separation_m, estimate_clock=estimate,
                             left_gyro_range_rad_s=left_range, right_gyro_range_rad_s=right_range, **merged)
