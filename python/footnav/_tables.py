"""A cohort's two tables, one row per step and one per recording, built from the tracked
recordings in their order: pandas DataFrames when pandas is installed, else dicts of numpy
arrays with the same columns."""

import numpy as np

try:
    import pandas as pd
except ImportError:  # pandas is optional: the tables are then dicts of arrays
    pd = None

AXES = ("x", "y", "z")


def _step_columns(recording_id, steps):
    n = len(steps)
    start, end = steps["p_start_w"], steps["p_end_w"]
    d = end - start
    cols = {
        "recording_id": np.full(n, recording_id, dtype=object),
        "step": steps["index"].astype(np.int64),
        "t_start_s": steps["t_start_s"],
        "t_end_s": steps["t_end_s"],
        "duration_s": steps["t_end_s"] - steps["t_start_s"],
        "first_sample": steps["first_sample"].astype(np.int64),
        "samples": steps["samples"].astype(np.int64),
    }
    for i, a in enumerate(AXES):
        cols[f"{a}_start_m"] = start[:, i]
    for i, a in enumerate(AXES):
        cols[f"{a}_end_m"] = end[:, i]
    cols["length_2d_m"] = np.hypot(d[:, 0], d[:, 1])
    cols["length_3d_m"] = np.sqrt(d[:, 0] ** 2 + d[:, 1] ** 2 + d[:, 2] ** 2)
    for i, a in enumerate(AXES):
        cols[f"velocity_error_{a}_mps"] = steps["velocity_error_w"][:, i]
    cols["vz_max_mps"] = steps["vz_max_mps"]
    cols["vz_min_mps"] = steps["vz_min_mps"]
    cols["height_class"] = steps["height_class"].astype(np.int64)
    cols["heading_rad"] = steps["heading_rad"]
    return cols


def _summary_row(result):
    entry, s = result["entry"], result["summary"]
    # The return error is only a figure of merit for a walk that ends where it began.
    closed = entry["closed_loop"]
    row = {
        "recording_id": entry["id"],
        "path": entry["path"],
        "method": s["method"],
        "samples": s["samples"],
        "steps": s["steps"],
        "distance_2d_m": s["distance_2d_m"],
        "duration_s": s["duration_s"],
    }
    for a, v in zip(AXES, s["final_position_m"]):
        row[f"final_{a}_m"] = v
    row["closed_loop"] = closed
    row["return_error_2d_m"] = s["return_error_2d_m"] if closed else np.nan
    row["return_error_3d_m"] = s["return_error_3d_m"] if closed else np.nan
    return row


SUMMARY_DTYPES = {"recording_id": object, "path": object, "method": object, "samples": np.int64,
                  "steps": np.int64, "closed_loop": bool}


def build_tables(results, frames=None):
    """(strides, summaries) of the tracked recordings. frames: True for DataFrames, False for
    dicts of arrays, None for DataFrames when pandas is installed."""
    if frames is None:
        frames = pd is not None
    if frames and pd is None:
        raise ValueError("frames=True needs pandas (Debian: python3-pandas)")
    parts = [_step_columns(r["entry"]["id"], r["steps"]) for r in results]
    names = list(_step_columns("", np.zeros(0, dtype=results[0]["steps"].dtype)))
    strides = {k: np.concatenate([p[k] for p in parts]) for k in names}
    rows = [_summary_row(r) for r in results]
    summaries = {k: np.array([row[k] for row in rows], dtype=SUMMARY_DTYPES.get(k, np.float64))
                 for k in rows[0]}
    if frames:
        return pd.DataFrame(strides), pd.DataFrame(summaries)
    return strides, summaries
