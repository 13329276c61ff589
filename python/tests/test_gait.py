"""footnav.gait gives what `footnav gait` writes, the streaming Tracker gives the same strides as
they become final, and arrays and recordings in go the same way as a path."""

import csv
import json
import math
import subprocess

import numpy as np
import pytest

import footnav
from conftest import recording

# The CSV's integer columns; the others are printed with 6 decimals (1 us, 1 um, 1 urad).
INTEGER_COLUMNS = ("stride", "bout", "ms_sample", "tc_sample", "ic_sample", "turn_pivot")
SUMMARIES = ("bouts", "walk")

CASES = [
    ("xio-gait-tracking/short_walk.csv", footnav.DEFAULT_METHOD),
    ("xio-gait-tracking/short_walk.csv", "paper"),
    ("openshoe/Measurement_100521_44.txt", "paper"),
    ("gaitmap/imu_sample.csv", "eskf"),
]


def columns(g):
    return [k for k in g if k not in SUMMARIES]


def run_cli(footnav_bin, path, method, tmp_path, *extra):
    out_csv, out_json = tmp_path / "strides.csv", tmp_path / "gait.json"
    subprocess.run([footnav_bin, "gait", path, "--method", method, "--csv", str(out_csv), "--json",
                    str(out_json), "-q", *extra], check=True, capture_output=True, timeout=120)
    with open(out_csv, newline="") as f:
        reader = csv.DictReader(f)
        rows = list(reader)
        header = reader.fieldnames
    return header, rows, json.loads(out_json.read_text())


def assert_matches_cli(g, header, rows, doc):
    assert columns(g) == header
    for name in header:
        v = g[name]
        assert isinstance(v, np.ndarray) and v.shape == (len(rows),), name
        printed = [r[name] for r in rows]
        if name in INTEGER_COLUMNS:
            assert v.dtype == np.int64, name
            assert list(v) == [int(p) for p in printed], name
        else:
            assert v.dtype == np.float64, name
            # An empty field is a value the stride does not have: NaN here.
            assert list(np.isnan(v)) == [p == "" for p in printed], name
            cli = np.array([float(p) for p in printed if p != ""])
            # Printed to 6 decimals; a time on a Unix clock (1.27e9 s, OpenShoe) also carries the
            # rounding of its own double, a few spacings of 2.4e-7 s.
            got = v[~np.isnan(v)]
            assert np.all(np.abs(got - cli) <= 0.5e-6 + 4 * np.spacing(np.abs(got))), name
    # The summaries come from the JSON writer of `footnav gait --json`: equal to the last bit.
    assert g["bouts"] == doc["bouts"]
    assert g["walk"] == doc["walk"]


@pytest.mark.parametrize("rel,method", CASES)
def test_gait_matches_cli(data_dir, footnav_bin, tmp_path, rel, method):
    path = recording(data_dir, rel)
    header, rows, doc = run_cli(footnav_bin, path, method, tmp_path)
    g = footnav.gait(path, method=method)
    assert len(rows) > 5, "the walk has strides"
    assert_matches_cli(g, header, rows, doc)
    assert g["walk"]["strides"] == len(rows) == sum(b["strides"] for b in g["bouts"])
    assert list(g["stride"]) == list(range(1, len(rows) + 1))


def test_gait_settings_and_smooth_match_cli(data_dir, footnav_bin, tmp_path):
    # The settings and smoothing of footnav.track, as `--set` and `--smooth` give them.
    path = recording(data_dir, "xio-gait-tracking/short_walk.csv")
    header, rows, doc = run_cli(footnav_bin, path, "eskf", tmp_path, "--smooth", "--set",
                                "zupt_velocity_std_mps=0.02")
    g = footnav.gait(path, method="eskf", smooth=True, zupt_velocity_std_mps=0.02)
    assert_matches_cli(g, header, rows, doc)


def test_arrays_and_recording_in(data_dir):
    path = recording(data_dir, "openshoe/Measurement_100521_44.txt")
    rec = footnav.read(path)
    from_path = footnav.gait(path, method="paper")
    for g in (footnav.gait(rec.t, rec.accel, rec.gyro, rec.mag, "paper"),
              footnav.gait(rec, method="paper"),
              # Any array-like: a list, a Fortran-ordered array.
              footnav.gait(list(rec.t), rec.accel, np.asfortranarray(rec.gyro), rec.mag, method="paper")):
        assert columns(g) == columns(from_path)
        for k in columns(g):
            assert np.array_equal(g[k], from_path[k], equal_nan=True), k
        assert g["bouts"] == from_path["bouts"] and g["walk"] == from_path["walk"]
    # Without the magnetometer the heading, and so the turning angles, differ; the times do not.
    no_mag = footnav.gait(rec.t, rec.accel, rec.gyro, method="paper")
    assert np.array_equal(no_mag["t_ic_s"], from_path["t_ic_s"])


def test_reader_options(data_dir):
    path = recording(data_dir, "gaitmap/imu_sample.csv")
    left = footnav.gait(path, method="eskf")
    right = footnav.gait(path, method="eskf", format="gaitmap-csv", sensor="right_sensor")
    rec = footnav.read(path, "gaitmap-csv", "right_sensor")
    assert np.array_equal(right["t_ic_s"], footnav.gait(rec, method="eskf")["t_ic_s"])
    assert len(left["stride"]) > 5 and len(right["stride"]) > 5
    assert not np.array_equal(left["t_ic_s"][:5], right["t_ic_s"][:5])


def test_no_strides():
    # Standing still: no stride, empty columns of the right types, no walk summary.
    n = 2000
    t = np.arange(n) / 200.0
    accel = np.tile([0.0, 0.0, 9.81], (n, 1))
    g = footnav.gait(t, accel, np.zeros((n, 3)))
    assert g["bouts"] == [] and g["walk"] is None
    assert all(len(g[k]) == 0 for k in columns(g))
    assert g["stride"].dtype == np.int64 and g["stride_length_m"].dtype == np.float64


@pytest.mark.parametrize("call,message", [
    (lambda p, r: footnav.gait(r.t, r.accel), "arrays t, accel"),
    (lambda p, r: footnav.gait(p, r.accel), "without accel"),
    (lambda p, r: footnav.gait(r, r.accel, r.gyro), "without accel"),
    (lambda p, r: footnav.gait(r.t, r.accel, r.gyro, format="xio-csv"), "format apply to a recording path"),
    (lambda p, r: footnav.gait(p, method="nope"), "method"),
    (lambda p, r: footnav.gait(p, no_such_setting=1.0), "unknown setting"),
    (lambda p, r: footnav.gait(p + ".absent"), "no such file"),
    (lambda p, r: footnav.gait(r.t[:-1], r.accel, r.gyro), "t"),
])
def test_errors(data_dir, call, message):
    path = recording(data_dir, "xio-gait-tracking/short_walk.csv")
    rec = footnav.read(path)
    with pytest.raises(ValueError, match=message):
        call(path, rec)


def test_as_frame(data_dir, monkeypatch):
    pd = pytest.importorskip("pandas", reason="python3-pandas (scripts/install-deps.sh)")
    path = recording(data_dir, "xio-gait-tracking/short_walk.csv")
    g = footnav.gait(path)
    frame = footnav.gait(path, as_frame=True)
    assert isinstance(frame, pd.DataFrame) and list(frame.columns) == columns(g)
    for k in columns(g):
        assert np.array_equal(frame[k].to_numpy(), g[k], equal_nan=True), k
        assert frame[k].dtype == g[k].dtype, k
    assert frame.attrs["bouts"] == g["bouts"] and frame.attrs["walk"] == g["walk"]
    monkeypatch.setattr(footnav._gait, "pd", None)
    with pytest.raises(ValueError, match="needs pandas"):
        footnav.gait(path, as_frame=True)
    assert isinstance(footnav.gait(path), dict)


def stream(rec, method, sizes, **kw):
    seen = []
    tr = footnav.Tracker(method, on_stride=seen.append, **kw)
    popped = []
    start = 0
    for n in sizes:
        end = min(start + int(n), len(rec))
        if end <= start:
            break
        mag = None if rec.mag is None else rec.mag[start:end]
        if end - start == 1:
            tr.push(float(rec.t[start]), rec.accel[start], rec.gyro[start], None if mag is None else mag[0])
        else:
            tr.push(rec.t[start:end], rec.accel[start:end], rec.gyro[start:end], mag)
        popped.append(tr.pop_strides())
        start = end
    tr.finish()
    popped.append(tr.pop_strides())
    return tr, popped, seen


@pytest.mark.parametrize("rel,method", [
    ("xio-gait-tracking/short_walk.csv", footnav.DEFAULT_METHOD),
    ("xio-gait-tracking/short_walk.csv", "paper"),
    ("openshoe/Measurement_100521_44.txt", "paper"),
    ("openshoe/Measurement_100521_44.txt", "eskf"),
])
def test_stream_strides_equal_batch(data_dir, rel, method):
    rec = footnav.read(recording(data_dir, rel))
    batch = footnav.gait(rec, method=method)
    rng = np.random.default_rng(3)
    sizes = rng.integers(1, 300, size=len(rec))
    sizes[::4] = 1
    tr, popped, seen = stream(rec, method, sizes)
    names = columns(batch)
    assert all(list(p) == names for p in popped)
    # Strides come out as they become final, over the walk, not all at the end.
    assert sum(len(p["stride"]) > 0 for p in popped[:-1]) > len(batch["stride"]) // 2
    for k in names:
        joined = np.concatenate([p[k] for p in popped])
        assert joined.dtype == batch[k].dtype, k
        assert np.array_equal(joined, batch[k], equal_nan=True), k
    # on_stride gets each stride once, in order, as a row of the same values.
    assert tr.strides == len(seen) == len(batch["stride"]) > 5
    for i, row in enumerate(seen):
        assert list(row) == names
        for k in names:
            b = batch[k][i]
            assert row[k] == b or (math.isnan(row[k]) and math.isnan(b)), (i, k)
        assert isinstance(row["stride"], int) and isinstance(row["t_ic_s"], float)
    whole = tr.gait()
    assert whole["bouts"] == batch["bouts"] and whole["walk"] == batch["walk"]
    for k in names:
        assert np.array_equal(whole[k], batch[k], equal_nan=True), k
    assert len(tr.pop_strides()["stride"]) == 0


def test_stream_gait_options(data_dir):
    rec = footnav.read(recording(data_dir, "xio-gait-tracking/short_walk.csv"))
    tr = footnav.Tracker(gait=False)
    tr.push(rec.t, rec.accel, rec.gyro)
    tr.finish()
    assert tr.strides == 0
    for call in (tr.pop_strides, tr.gait):
        with pytest.raises(ValueError, match="gait=False"):
            call()
    with pytest.raises(ValueError, match="on_stride needs gait=True"):
        footnav.Tracker(gait=False, on_stride=print)
    with pytest.raises(ValueError, match="on_stride"):
        footnav.Tracker(on_stride=3)
    # Without the history the strides still come; gait() needs the history.
    tr = footnav.Tracker("paper", keep_history=False)
    tr.push(rec.t, rec.accel, rec.gyro)
    tr.finish()
    assert len(tr.pop_strides()["stride"]) == tr.strides == len(footnav.gait(rec, method="paper")["stride"])
    with pytest.raises(ValueError, match="keep_history"):
        tr.gait()
    # reset() starts the strides again.
    tr.reset()
    assert tr.strides == 0 and len(tr.pop_strides()["stride"]) == 0
