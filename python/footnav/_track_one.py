"""The unit of work of a cohort: one recording read and tracked, returned as plain picklable
values (numpy arrays and dicts) so that it can run on any Dask worker."""

import numpy as np

from . import _core


def _with_stated_range(settings, rec):
    """settings with the gyro range the file states, unless gyro_range_rad_s is set (0: off)."""
    if rec.gyro_range_rad_s > 0 and "gyro_range_rad_s" not in settings:
        return {**settings, "gyro_range_rad_s": rec.gyro_range_rad_s}
    return settings


def track_entry(entry, method, settings):
    """{"entry", "summary", "steps"} of one recording; a reader or tracker error names the
    recording."""
    try:
        rec = _core.read(entry["path"], entry["format"], entry["sensor"])
        res = _core.track(rec.t, rec.accel, rec.gyro, rec.mag, method, **_with_stated_range(settings, rec))
    except ValueError as e:
        raise ValueError(f"recording {entry['id']}: {e}") from None
    # A copy: the result's arrays view memory the (unpicklable) TrackResult owns.
    return {"entry": entry, "summary": res.summary, "steps": np.array(res.steps, copy=True)}
