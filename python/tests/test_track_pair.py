"""footnav.track_pair: both feet of one walker, as `footnav track --left L --right R` tracks them."""

import csv
import json
import subprocess

import numpy as np
import pytest

import footnav
from conftest import recording

GAITMAP = "gaitmap/imu_sample.csv"
STEP_COLUMNS = ("foot", "stride", "t_ic_s", "straight", "step_length_m", "stride_width_m", "double_support_s")


@pytest.fixture(scope="module")
def gaitmap(data_dir):
    return recording(data_dir, GAITMAP)


@pytest.fixture(scope="module")
def fused(gaitmap):
    return footnav.track_pair(gaitmap, gaitmap)


def run_cli(footnav_bin, left, right, tmp_path, *extra):
    summary, steps = tmp_path / "s.json", tmp_path / "steps.csv"
    subprocess.run([footnav_bin, "track", "--left", left, "--right", right, "--summary", str(summary),
                    "--steps", str(steps), "-q", *extra], check=True, capture_output=True, timeout=300)
    with open(summary) as f:
        doc = json.load(f)
    with open(steps, newline="") as f:
        rows = list(csv.DictReader(f))
    return doc, rows


def test_same_file_matches_cli(gaitmap, fused, footnav_bin, tmp_path):
    doc, rows = run_cli(footnav_bin, gaitmap, gaitmap, tmp_path)
    res = fused
    pair = doc["pair"]
    # One file with both feet: one clock, nothing estimated.
    assert res.clock["estimated"] is False and pair["clock"]["estimated"] is False
    assert res.clock["offset_s"] == 0 and res.clock["drift"] == 0
    assert res.fused and res.method == footnav.DEFAULT_METHOD

    assert len(res.steps["foot"]) == pair["steps"] == len(rows) > 10
    assert res.constraint["updates"] == pair["constraint_updates"] > 0
    assert res.constraint["rejected"] == pair["constraint_rejected"]
    assert res.constraint["step_reach_m"] == pytest.approx(pair["step_reach_m"], rel=0, abs=1e-12)
    assert res.constraint["max_after"] == pytest.approx(pair["max_normalised_separation"], rel=0, abs=1e-12)
    assert res.frame["ready"] is pair["frame_ready"] is True
    assert res.frame["ready_t_s"] == pytest.approx(pair["frame_ready_t_s"], rel=0, abs=1e-12)
    assert np.degrees(res.frame["yaw_right_to_left_rad"]) == pytest.approx(pair["yaw_right_to_left_deg"], abs=1e-9)
    assert float(np.max(res.separation_m)) == pytest.approx(pair["max_separation_m"], rel=0, abs=1e-12)

    for foot in ("left", "right"):
        mine, cli = getattr(res, foot).summary, doc[foot]
        assert mine["steps"] == cli["steps"] > 5, foot
        assert mine["samples"] == cli["samples"], foot
        assert np.allclose(mine["final_position_m"], cli["final_position_m"], rtol=0, atol=1e-9), foot
        assert mine["distance_2d_m"] == pytest.approx(cli["distance_2d_m"], rel=0, abs=1e-9), foot
        # The summary's final position is the last pose, in the pair's world.
        assert mine["final_position_m"] == pytest.approx(tuple(getattr(res, foot).position[-1]), abs=0), foot

    # Every step, as the steps CSV writes it.
    assert list(res.steps["foot"]) == [r["foot"] for r in rows]
    assert np.array_equal(res.steps["stride"], [int(r["stride"]) for r in rows])
    assert np.array_equal(res.steps["straight"], [r["straight"] == "1" for r in rows])
    assert np.allclose(res.steps["t_ic_s"], [float(r["t_ic_s"]) for r in rows], rtol=0, atol=1e-9)
    for col in ("step_length_m", "stride_width_m", "double_support_s"):
        cli = np.array([float(r[col]) if r[col] else np.nan for r in rows])
        assert np.array_equal(np.isnan(res.steps[col]), np.isnan(cli)), col
        assert np.allclose(res.steps[col], cli, rtol=0, atol=1e-6, equal_nan=True), col
    assert pair["step_length_m"]["mean"] == pytest.approx(np.nanmean(res.steps["step_length_m"]), abs=1e-9)


def test_result_shapes(fused):
    res = fused
    n = len(res.left)
    assert list(res.steps) == list(STEP_COLUMNS)
    assert res.steps["stride"].dtype == np.int64 and res.steps["straight"].dtype == np.bool_
    assert set(res.steps["foot"]) == {"left", "right"}
    assert np.all(np.diff(res.steps["t_ic_s"]) >= 0)
    assert res.body["t_s"].shape == (n,) and res.body["p_w"].shape == (n, 3) and res.separation_m.shape == (n,)
    assert np.array_equal(res.body["t_s"], res.left.t)
    # On one clock the right's samples are the left's: the body is mid-foot, the separation their distance.
    assert np.array_equal(res.right.t, res.left.t)
    assert np.allclose(res.body["p_w"], (res.left.position + res.right.position) / 2, rtol=0, atol=1e-12)
    assert np.allclose(res.separation_m, np.linalg.norm(res.left.position - res.right.position, axis=1),
                       rtol=0, atol=1e-12)
    # Each foot has its strides, as footnav.gait gives them.
    for foot in (res.left, res.right):
        assert len(foot.strides["stride"]) > 5 and foot.strides["walk"] is not None
    assert set(res.clock) == {"estimated", "offset_s", "drift", "reference_t_s", "offset_std_s", "drift_std",
                              "windows"}
    assert set(res.frame) == {"ready", "ready_t_s", "yaw_right_to_left_rad"}
    assert set(res.constraint) == {"step_reach_m", "updates", "rejected", "max_before", "max_after"}
    assert "PairResult" in repr(res)


def test_unfused_feet_are_each_foot_alone(gaitmap, fused):
    res = footnav.track_pair(gaitmap, gaitmap, fuse=False)
    assert not res.fused and res.constraint["updates"] == 0
    alone = {}
    for foot in ("left", "right"):
        rec = footnav.read(gaitmap, sensor=f"{foot}_sensor")
        alone[foot] = footnav.track(rec.t, rec.accel, rec.gyro, rec.mag)
    # The left foot's world is the pair's: its track is that of the left sensor alone.
    left, lone = res.left, alone["left"]
    assert np.array_equal(left.t, lone.t)
    assert np.array_equal(left.position, lone.position)
    assert np.array_equal(left.quaternion, lone.quaternion)
    assert np.array_equal(left.stance, lone.stance)
    assert np.array_equal(left.steps, lone.steps)
    assert left.summary == lone.summary
    # The right is the right sensor alone, turned about the vertical and shifted into the pair's world.
    right, rone = res.right, alone["right"]
    assert res.frame["ready"]
    assert np.array_equal(right.t, rone.t) and np.array_equal(right.stance, rone.stance)
    yaw = res.frame["yaw_right_to_left_rad"]
    c, s = np.cos(yaw), np.sin(yaw)
    rot = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    turned = rone.position @ rot.T
    shift = right.position[0] - turned[0]
    assert np.max(np.abs(right.position - (turned + shift))) < 1e-9
    assert np.max(np.abs(right.velocity - rone.velocity @ rot.T)) < 1e-9
    assert right.summary["steps"] == rone.summary["steps"] > 5
    assert right.summary["distance_2d_m"] == pytest.approx(rone.summary["distance_2d_m"], rel=0, abs=1e-9)
    # ... a different track from the fused one (the constraint bound there).
    assert np.max(np.abs(fused.right.position - right.position)) > 1e-3


def test_arrays_and_recordings_give_the_same_pair(gaitmap, fused):
    left = footnav.read(gaitmap, sensor="left_sensor")
    right = footnav.read(gaitmap, sensor="right_sensor")
    # Recordings of one file: one clock, as for the path.
    from_recs = footnav.track_pair(left, right)
    assert from_recs.clock["estimated"] is False
    from_arrays = footnav.track_pair((left.t, left.accel, left.gyro, left.mag), (right.t, right.accel, right.gyro),
                                     clock="common")
    for res in (from_recs, from_arrays):
        assert np.array_equal(res.left.position, fused.left.position)
        assert np.array_equal(res.right.position, fused.right.position)
        assert res.constraint == fused.constraint


def test_settings_reach_the_trackers(gaitmap, fused):
    # A stated reach is the reach in force.
    res = footnav.track_pair(gaitmap, gaitmap, reach_m=0.6)
    assert res.constraint["step_reach_m"] == pytest.approx(0.6)
    assert res.constraint["updates"] != fused.constraint["updates"]
    # Settings as a dict and as keywords are the same.
    a = footnav.track_pair(gaitmap, gaitmap, settings={"use_magnetometer": False})
    b = footnav.track_pair(gaitmap, gaitmap, use_magnetometer=False)
    assert np.array_equal(a.left.position, b.left.position)
    with pytest.raises(ValueError, match="twice"):
        footnav.track_pair(gaitmap, gaitmap, settings={"smooth": True}, smooth=True)


def test_xsens_pair_clock_is_estimated(data_dir):
    left = recording(data_dir, "ipol-xsens/1-1_lf.txt")
    right = recording(data_dir, "ipol-xsens/1-1_rf.txt")
    res = footnav.track_pair(left, right)
    assert res.clock["estimated"] is True
    assert abs(res.clock["offset_s"]) < 0.05
    assert res.clock["windows"] > 0 and 0 < res.clock["offset_std_s"] < 0.05
    assert res.left.summary["steps"] > 5 and res.right.summary["steps"] > 5
    # Told the clocks are one, nothing is estimated.
    common = footnav.track_pair(left, right, clock="common")
    assert common.clock["estimated"] is False and common.clock["offset_s"] == 0


def test_errors(gaitmap):
    with pytest.raises(ValueError, match="nope"):
        footnav.track_pair(gaitmap, gaitmap, method="nope")
    # The paper's chain has no filter to fuse: track_pair says so.
    with pytest.raises(ValueError, match="two feet are fused with a causal ESKF method, not `paper`"):
        footnav.track_pair(gaitmap, gaitmap, method="paper")
    apart = footnav.track_pair(gaitmap, gaitmap, method="paper", fuse=False)
    assert apart.method == "paper" and apart.left.summary["steps"] > 5
    with pytest.raises(ValueError, match="clock"):
        footnav.track_pair(gaitmap, gaitmap, clock="sometimes")
    with pytest.raises(ValueError, match="leg_length_m"):
        footnav.track_pair(gaitmap, gaitmap, leg_length_m=-1.0)
    with pytest.raises(ValueError, match="no_such_setting"):
        footnav.track_pair(gaitmap, gaitmap, no_such_setting=1)
    with pytest.raises(ValueError, match="no such file"):
        footnav.track_pair(gaitmap, gaitmap + ".missing")
    with pytest.raises(ValueError, match="right foot"):
        footnav.track_pair(gaitmap, 42)
    rec = footnav.read(gaitmap, sensor="left_sensor")
    with pytest.raises(ValueError, match="format"):
        footnav.track_pair(rec, rec, format="gaitmap-csv")
