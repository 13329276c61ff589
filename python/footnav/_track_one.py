"""The unit of work of a cohort: one recording read and tracked, returned as plain picklable
values (numpy arrays and dicts) so that it can run on any Dask worker."""

import numpy as np

from . import _core


def track_entry(entry, method, settings):
    """{"entry", "summary", "steps"} of one recording; a reader or tracker error names the
    recording."""
    try:
        rec = _core.read(entry["path"], entry["format"], entry["sensor"])
        res = _core.track(rec.t, rec.accel, rec.gyro, rec.mag, method, **settings)
    except ValueError as e:
        raise ValueError(f"recording {entry['id']}: {e}") from None
    # A copy: the result's arrays view memory the (unpicklable) TrackResult owns.
    return {"entry": entry, "summary": res.summary, "steps": np.array(res.steps, copy=True)}
