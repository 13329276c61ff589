"""Which recordings a cohort tracks: the entries of a manifest, or a list of files whose format
is detected from their content as `footnav track` does."""

import os

from . import _core


def recording_entries(recordings):
    """A list of {"id", "path", "format", "sensor", "closed_loop"} from a manifest path or a list
    of recording paths. closed_loop says whether the return error is a figure of merit: from the
    manifest's truth, and True for plain files (which carry no truth to say otherwise)."""
    if isinstance(recordings, (str, os.PathLike)):
        try:
            manifest = _core._read_manifest(os.fspath(recordings))
        except ValueError as e:
            # One path is read as a manifest: say so, for whoever meant a single recording.
            raise ValueError(f"recordings (a manifest, or a list of recording paths): {e}") from None
        return [
            {"id": r["id"], "path": r["path"], "format": r["format"], "sensor": r["sensor"],
             "closed_loop": "closed_loop" in r["truth"]}
            for r in manifest
        ]
    try:
        paths = [os.fspath(p) for p in recordings]
    except TypeError:
        raise ValueError("recordings: expected a manifest path or a list of recording paths") from None
    if not paths:
        raise ValueError("recordings: the list is empty")
    seen = set()
    for p in paths:
        if p in seen:
            raise ValueError(f"recordings: {p} is listed twice")
        seen.add(p)
    # The path as given is the recording's id: unique, and what the caller knows it by.
    return [{"id": p, "path": p, "format": "auto", "sensor": None, "closed_loop": True} for p in paths]
