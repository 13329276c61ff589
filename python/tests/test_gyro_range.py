"""A raw counts file that states its gyro's range (gyro_fs_dps): footnav.read gives it, and
footnav.gait and footnav.track_pair pass it to the tracker as `footnav gait` and `footnav track
--left --right` do, unless the setting gyro_range_rad_s is given (0: off)."""

import json
import math
import subprocess

import footnav
from test_gait import assert_matches_cli, run_cli

FS250_RAD_S = 32767 / 131 * math.pi / 180  # what the counts hold at +-250 deg/s


def simulate(footnav_bin, tmp_path, *extra):
    subprocess.run([footnav_bin, "simulate", "--scenario", "rectangle", "--seed", "3", "--rate", "200",
                    "--gyro-fs-dps", "250", "--format", "raw-counts-csv", "-q", *extra], check=True)


def test_read_gait_and_pair_take_the_files_range(footnav_bin, tmp_path):
    path = str(tmp_path / "walk.csv")
    simulate(footnav_bin, tmp_path, "-o", path)
    rec = footnav.read(path)
    assert abs(rec.gyro_range_rad_s - FS250_RAD_S) < 1e-6

    header, rows, doc = run_cli(footnav_bin, path, "eskf", tmp_path)
    stated = footnav.gait(path, method="eskf")
    assert_matches_cli(stated, header, rows, doc)
    assert_matches_cli(footnav.gait(rec, method="eskf"), header, rows, doc)
    off = footnav.gait(path, method="eskf", gyro_range_rad_s=0)
    assert list(off["stride_length_m"]) != list(stated["stride_length_m"])

    left, right = str(tmp_path / "l.csv"), str(tmp_path / "r.csv")
    simulate(footnav_bin, tmp_path, "--pair", "--out-left", left, "--out-right", right)
    summary = tmp_path / "pair.json"
    subprocess.run([footnav_bin, "track", "--left", left, "--right", right, "--method", "eskf", "-q",
                    "--summary", str(summary)], check=True)
    cli = json.loads(summary.read_text())
    pair = footnav.track_pair(left, right, method="eskf")
    pair_off = footnav.track_pair(left, right, method="eskf", gyro_range_rad_s=0)
    for foot in ("left", "right"):
        got = getattr(pair, foot).summary["return_error_2d_m"]
        assert abs(got - cli[foot]["return_error_2d_m"]) < 1e-9, foot
        assert got < 0.5 * getattr(pair_off, foot).summary["return_error_2d_m"], foot
