#!/usr/bin/env python3
"""The per-recording table of the README: the bound-relevant figure of every recording of a
manifest, from two `footnav eval --json` files (before, after). Standard library only.

usage: recordings-table.py MANIFEST BEFORE.json AFTER.json
"""
import json
import sys


def figure(kinds, m):
    """The figures a recording's truth gives, as one short text."""
    if m is None:
        return "failed"
    parts = []
    if "mocap" in kinds and "armse_2d_m" in m:
        text = f"ARMSE {m['armse_2d_m']:.3f} m"
        if "armse_over_pyshoe_best" in m:
            text += f" ({m['armse_over_pyshoe_best']:.2f}x)"
        parts.append(text)
    if "closed_loop" in kinds:
        parts.append(f"return {m['return_error_pct']:.2f} % / {m['return_error_3d_m']:.2f} m")
    if "footprints" in kinds and "footprint_rmse_m" in m:
        parts.append(f"footprints {m['footprint_rmse_m']:.3f} m")
    if "strides_true" in m:
        parts.append(f"strides {m['strides_detected']}/{m['strides_true']}")
    if "height_direction" in kinds and "height_direction_ok" in m:
        parts.append("height " + ("right" if m["height_direction_ok"] else "wrong"))
    if m.get("stride_length_ratio") is not None:
        parts.append(f"stride ratio {m['stride_length_ratio']:.3f}")
    return "; ".join(parts) if parts else "-"


def main(manifest_path, before_path, after_path):
    manifest = json.load(open(manifest_path))["recordings"]
    runs = [{r["id"]: r.get("metrics") for r in json.load(open(p))["recordings"]}
            for p in (before_path, after_path)]
    print("| recording | before | after |")
    print("|---|---|---|")
    for rec in manifest:
        kinds = {t["kind"] for t in rec["truth"]}
        cells = [figure(kinds, run.get(rec["id"])) for run in runs]
        print(f"| {rec['id']} | {cells[0]} | {cells[1]} |")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__.strip().splitlines()[-1])
    main(*sys.argv[1:])
