"""footnav.cohort: many recordings tracked in parallel with Dask, on this machine's threads or
processes, or on any Dask cluster through a distributed.Client."""

from typing import Any, NamedTuple, Optional

from . import _core
from ._files import resolve_file_format, write_tables
from ._recordings import recording_entries
from ._tables import build_tables
from ._track_one import track_entry

SCHEDULERS = ("threads", "processes", "sync")


class Cohort(NamedTuple):
    strides: Any
    """One row per step per recording (recording_id, step, times, positions, lengths, ...)."""
    summaries: Any
    """One row per recording (steps, distance, duration, final position, return error)."""
    files: Optional[list]
    """The two files written to out_dir, or None."""


def _check_settings(method, settings):
    # On the caller's side, before any task is sent: a typo should not fail on every worker.
    if method not in _core.METHODS:
        raise ValueError(f"method: {method!r} is not one of {', '.join(_core.METHODS)}")
    known = _core.default_settings(method)
    for name in settings:
        if name not in known and name not in ("use_magnetometer", "smooth", "mag_calibration"):
            raise ValueError(f"unknown setting {name!r} for method {method} "
                             f"(footnav.default_settings({method!r}) lists them)")


def cohort(recordings, method=_core.DEFAULT_METHOD, *, client=None, scheduler="threads",
           workers=None, out_dir=None, file_format="auto", frames=None, **settings):
    """Tracks every recording and returns Cohort(strides, summaries, files).

    recordings: a manifest path (schema footnav-manifest/1: its ids, formats and truth) or a
    list of recording paths (format detected as `footnav track` does; the path is the id).
    method, settings: as footnav.track, the same for every recording.
    client: a distributed.Client; the recordings are tracked on its cluster. Without one,
    Dask's local `scheduler` runs them: "threads" (the tracker releases the GIL), "processes"
    or "sync" (one after the other, in this thread); workers: how many (None: all cores).
    out_dir: also write strides and summaries there, as `file_format` ("auto": Parquet when
    pyarrow is installed, else CSV).
    frames: pandas DataFrames (True), dicts of numpy arrays (False), or DataFrames when pandas
    is installed (None).
    The rows follow the recordings' order whatever the order in which they finish. The return
    error is NaN for a manifest recording without closed_loop truth.
    """
    try:
        import dask
    except ImportError:
        raise ImportError("footnav.cohort needs Dask (Debian: python3-dask; "
                          "python3-distributed for a cluster)") from None
    entries = recording_entries(recordings)
    _check_settings(method, settings)
    if out_dir is not None:
        resolve_file_format(file_format)
    if client is None and scheduler not in SCHEDULERS:
        raise ValueError(f"scheduler: {scheduler!r} is not one of {', '.join(SCHEDULERS)}")

    # pure: a task's key is a hash of its arguments, so two cohorts on one client never share keys
    # unless they would compute the same thing.
    tasks = [dask.delayed(track_entry, pure=True)(e, method, settings) for e in entries]
    if client is not None:
        results = client.gather(client.compute(tasks))
    else:
        options = {} if workers is None else {"num_workers": workers}
        results = list(dask.compute(*tasks, scheduler=scheduler, **options))

    strides, summaries = build_tables(results, frames)
    files = write_tables(strides, summaries, out_dir, file_format) if out_dir is not None else None
    return Cohort(strides, summaries, files)
