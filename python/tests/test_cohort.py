"""footnav.cohort: the same tables on a Dask cluster as one after the other, and the same
figures as footnav.track on each recording."""

import json
import os

import numpy as np
import pytest

import footnav

pd = pytest.importorskip("pandas", reason="python3-pandas (scripts/install-deps.sh)")
distributed = pytest.importorskip("distributed", reason="python3-distributed (scripts/install-deps.sh)")


@pytest.fixture(scope="module")
def manifest(data_dir):
    """The shared manifest, whole (its 69 recordings track in about a second), and its entries."""
    path = data_dir / "manifest.json"
    if not path.is_file():
        pytest.skip(f"{path} is absent")
    entries = json.loads(path.read_text())["recordings"]
    for r in entries:
        r["path"] = str(data_dir / r["path"])
    return path, entries


@pytest.fixture(scope="module")
def serial(manifest, tmp_path_factory):
    """One recording after the other in this thread, the tables also written as CSV."""
    out = tmp_path_factory.mktemp("serial")
    return footnav.cohort(manifest[0], scheduler="sync", out_dir=out, file_format="csv")


def test_cluster_gives_the_serial_tables(manifest, serial):
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        clustered = footnav.cohort(manifest[0], client=client)
    threads = footnav.cohort(manifest[0])  # the default: this machine's threads
    for other in (clustered, threads):
        pd.testing.assert_frame_equal(other.strides, serial.strides, check_exact=True)
        pd.testing.assert_frame_equal(other.summaries, serial.summaries, check_exact=True)
    assert clustered.files is None and threads.files is None


def test_tables_follow_the_manifest(manifest, serial):
    entries = manifest[1]
    s, st = serial.summaries, serial.strides
    assert list(s["recording_id"]) == [r["id"] for r in entries]
    assert list(st["recording_id"].unique()) == [r["id"] for r in entries if any(st["recording_id"] == r["id"])]
    counts = st.groupby("recording_id", sort=False).size()
    for rid, steps in zip(s["recording_id"], s["steps"]):
        assert counts.get(rid, 0) == steps, rid
    assert s["steps"].sum() > 0 and len(st) == s["steps"].sum()
    # Steps are numbered 1.. within each recording, in time order.
    for _, g in st.groupby("recording_id", sort=False):
        assert list(g["step"]) == list(range(1, len(g) + 1))
        assert np.all(np.diff(g["t_start_s"].to_numpy()) > 0)
    # The return error where the truth is a closed loop, NaN elsewhere.
    closed = np.array(["closed_loop" in [t["kind"] for t in r["truth"]] for r in entries])
    assert np.array_equal(s["closed_loop"].to_numpy(), closed)
    assert closed.any() and not closed.all(), "the subset should have both kinds"
    assert s.loc[closed, "return_error_2d_m"].notna().all()
    assert s.loc[~closed, "return_error_2d_m"].isna().all()


def test_rows_are_what_track_gives(manifest, serial):
    # The first recording of each format: every reader the manifest uses.
    firsts = {}
    for entry in manifest[1]:
        firsts.setdefault(entry["format"], entry)
    assert len(firsts) >= 3
    for entry in firsts.values():
        rec = footnav.read(entry["path"], entry["format"], entry.get("sensor"))
        res = footnav.track(rec.t, rec.accel, rec.gyro, rec.mag)
        row = serial.summaries.set_index("recording_id").loc[entry["id"]]
        assert row["method"] == footnav.DEFAULT_METHOD == res.summary["method"]
        assert row["steps"] == res.summary["steps"] and row["samples"] == len(res)
        assert [row["final_x_m"], row["final_y_m"], row["final_z_m"]] == list(res.summary["final_position_m"])
        assert row["distance_2d_m"] == res.summary["distance_2d_m"]
        g = serial.strides[serial.strides["recording_id"] == entry["id"]]
        assert np.array_equal(g[["x_end_m", "y_end_m", "z_end_m"]].to_numpy(), res.steps["p_end_w"])
        assert np.array_equal(g["t_end_s"].to_numpy(), res.steps["t_end_s"])
        d = res.steps["p_end_w"] - res.steps["p_start_w"]
        assert np.allclose(g["length_2d_m"].to_numpy(), np.hypot(d[:, 0], d[:, 1]), rtol=0, atol=1e-12)


def test_paths_are_read_as_the_cli_reads_them(data_dir):
    # Three readers, each found by content: xio CSV, OpenShoe text, pyshoe .mat.
    paths = [str(data_dir / p) for p in ("xio-gait-tracking/short_walk.csv",
                                         "openshoe/Measurement_100521_44.txt",
                                         "pyshoe-vicon/2017-11-22-11-50-42.mat")]
    for p in paths:
        if not os.path.isfile(p):
            pytest.skip(f"{p} is absent")
    c = footnav.cohort(paths, "paper", scheduler="sync")
    assert list(c.summaries["recording_id"]) == paths
    assert c.summaries["closed_loop"].all(), "plain files carry no truth: every return error is given"
    for p, steps, method in zip(paths, c.summaries["steps"], c.summaries["method"]):
        rec = footnav.read(p)
        assert method == "paper"
        assert steps == footnav.track(rec.t, rec.accel, rec.gyro, rec.mag, method="paper").summary["steps"]


def test_dicts_without_pandas(manifest, serial, monkeypatch, tmp_path):
    monkeypatch.setattr(footnav._tables, "pd", None)
    c = footnav.cohort(manifest[0], scheduler="sync", out_dir=tmp_path, file_format="csv")
    for table, frame in ((c.strides, serial.strides), (c.summaries, serial.summaries)):
        assert isinstance(table, dict) and list(table) == list(frame.columns)
        for k, v in table.items():
            assert isinstance(v, np.ndarray) and len(v) == len(frame), k
            if v.dtype.kind == "f":
                assert np.array_equal(v, frame[k].to_numpy(), equal_nan=True), k
            else:
                assert list(v) == list(frame[k]), k
    # Written without pandas, the files say what pandas writes.
    for a, b in zip(serial.files, c.files):
        assert open(a).read() == open(b).read(), b
    with pytest.raises(ValueError, match="needs pandas"):
        footnav.cohort(manifest[0], scheduler="sync", frames=True)


def test_csv_files_read_back(serial):
    assert [os.path.basename(f) for f in serial.files] == ["strides.csv", "summaries.csv"]
    for f, frame in zip(serial.files, (serial.strides, serial.summaries)):
        back = pd.read_csv(f, float_precision="round_trip", keep_default_na=False, na_values=[""])
        pd.testing.assert_frame_equal(back, frame, check_exact=True, check_dtype=False)


@pytest.mark.parametrize("call,message", [
    (lambda d: footnav.cohort(str(d / "no-such-manifest.json")), "no-such-manifest.json"),
    (lambda d: footnav.cohort([]), "recordings: the list is empty"),
    (lambda d: footnav.cohort(__file__), r"recordings \(a manifest, or a list of recording paths\): .*not valid JSON"),
    (lambda d: footnav.cohort(["a.csv", "a.csv"]), "a.csv is listed twice"),
    (lambda d: footnav.cohort([str(d / "missing.csv")], scheduler="sync"), "missing.csv: no such file"),
    (lambda d: footnav.cohort(42), "a manifest path or a list"),
    (lambda d: footnav.cohort(["x.csv"], "nope"), "method: 'nope' is not one of"),
    (lambda d: footnav.cohort(["x.csv"], heading_kpp=1.0), "unknown setting 'heading_kpp'"),
    (lambda d: footnav.cohort(["x.csv"], scheduler="gpu"), "scheduler: 'gpu'"),
    (lambda d: footnav.cohort(["x.csv"], out_dir=str(d), file_format="xlsx"), "file_format: 'xlsx'"),
])
def test_bad_input_is_one_clear_error(tmp_path, call, message):
    with pytest.raises(ValueError, match=message) as e:
        call(tmp_path)
    assert "\n" not in str(e.value)


def test_parquet_needs_pyarrow(tmp_path):
    try:
        import pyarrow  # noqa: F401
    except ImportError:
        with pytest.raises(ValueError, match="needs pyarrow"):
            footnav.cohort(["x.csv"], out_dir=str(tmp_path), file_format="parquet")
    else:
        pytest.skip("pyarrow is installed: the Parquet files are written")
