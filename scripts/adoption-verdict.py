#!/usr/bin/env python3
"""The adoption rule of a default change (docs/tuning.md), on two `footnav eval --json` files.

Per recording its primary error (ARMSE 2D against motion capture; the 3D return error of a
closed loop; the footprint RMSE; otherwise the stride count's error), the ratio candidate / base,
and the geometric mean of the ratios per group. Verdict: adopt when the mean over the groups of
the group geometric means is <= 0.95 and no group is above 1.05. Standard library only.

usage: adoption-verdict.py MANIFEST BASE.json[#METHOD] CANDIDATE.json[#METHOD] [--without SOURCE]
       adoption-verdict.py MANIFEST BASE.json[#METHOD] --loso CANDIDATE... 
       adoption-verdict.py MANIFEST BASE.json[#METHOD] --loto SOURCE CANDIDATE...
  BASE / CANDIDATE: an `eval --json` file, or one written by `eval --compare A,B,...` with the
  run's column name after '#' (without it, its first run; with '#*' every run of the file).
  --without SOURCE: leave a source's groups out (SOURCE one of the names printed in the table's
  `source` column).
  --loso: a scan's leave-one-source-out figures. For each source, the candidate a scan would
  choose without that source's recordings (the lowest mean of the group means over the other
  sources), and what that choice gives on the source left out, beside the choice made on all.
  --loto SOURCE: the same leave-one-out per recording of SOURCE (a trial's ratio to BASE under
  the candidate chosen without that trial, beside the choice made on all), with the group means
  of those ratios.
"""
import argparse
import json
import math
import sys

ADOPT_MEAN = 0.95
STOP_GROUP = 1.05

# pyshoe's Vicon trials by the motion the source recorded (../shared/datasets/INDEX.md): walks,
# runs, and the 2018-02-09 recordings' crawling, shuffling and other motions.
VICON_WALKS = {"2017-11-22-11-22-03", "2017-11-22-11-50-42", "2017-11-22-11-23-25", "2017-11-22-11-30-14"}
VICON_RUNS = {"2017-11-27-11-11-24", "2017-11-22-11-44-47", "2017-11-27-11-11-53", "2017-11-27-11-18-11",
              "2017-11-27-11-22-22", "2017-12-15-18-01-18"}

# Groups and the source each belongs to, in the table's order.
GROUPS = [("Vicon walks", "vicon"), ("Vicon runs", "vicon"), ("Vicon other motions", "vicon"),
          ("x-io loops", "xio"), ("OpenShoe loops", "openshoe"), ("MicroStrain footprints", "microstrain"),
          ("gaitmap", "gaitmap"), ("Xsens", "xsens")]


def vicon_group(path):
    trial = path.rsplit("/", 1)[-1].removesuffix(".mat")
    if trial in VICON_WALKS:
        return "Vicon walks"
    if trial in VICON_RUNS:
        return "Vicon runs"
    if trial.startswith("2018-02-09"):
        return "Vicon other motions"
    return None


def group_of(rec):
    fmt = rec["format"]
    if fmt == "pyshoe-mat":
        return vicon_group(rec["path"])
    return {"xio-ngimu-csv": "x-io loops", "ximu-csv": "x-io loops", "openshoe-txt": "OpenShoe loops",
            "microstrain-csv": "MicroStrain footprints", "gaitmap-csv": "gaitmap", "xsens-txt": "Xsens"}.get(fmt)


def primary(metrics):
    """(name, error, is_count) of a recording's primary error, or None."""
    for name in ("armse_2d_m", "return_error_3d_m", "footprint_rmse_m"):
        v = metrics.get(name)
        if v is not None:
            return name, float(v), False
    if metrics.get("strides_true") is not None and metrics.get("strides_detected") is not None:
        return "stride_count_error", abs(float(metrics["strides_detected"]) - float(metrics["strides_true"])), True
    if metrics.get("height_direction_ok") is not None:
        return "height_direction_wrong", 0.0 if metrics["height_direction_ok"] else 1.0, True
    return None


def ratio(base, cand, is_count):
    # A count's error is often 0: (1 + |error|) on both sides keeps the ratio defined.
    if is_count:
        return (1 + cand) / (1 + base)
    floor = 1e-3  # m: below a millimetre, errors are equal
    return max(cand, floor) / max(base, floor)


def load_runs(spec):
    """FILE, FILE#METHOD or FILE#*: runs of an `eval --json` file."""
    path, _, method = spec.partition("#")
    doc = json.load(open(path))
    runs = doc if isinstance(doc, list) else [doc]
    return runs if method == "*" else [load_run(spec)]


def load_run(spec):
    """FILE or FILE#METHOD: one run of an `eval --json` file."""
    path, _, method = spec.partition("#")
    doc = json.load(open(path))
    runs = doc if isinstance(doc, list) else [doc]
    if not method:
        return runs[0]
    for run in runs:
        if run.get("method") == method:
            return run
    sys.exit(f"{path}: no run named {method} (it has {', '.join(r.get('method', '?') for r in runs)})")


def by_id(run):
    return {r["id"]: r for r in run["recordings"]}


def verdict(manifest, base, cand, without=None, without_id=None):
    rows, groups = [], {g: [] for g, _ in GROUPS}
    source = dict(GROUPS)
    b, c = by_id(base), by_id(cand)
    for rec in manifest["recordings"]:
        g = group_of(rec)
        if g is None or (without and source[g] == without) or rec["id"] == without_id:
            continue
        rb, rc = b.get(rec["id"]), c.get(rec["id"])
        mb = (rb or {}).get("metrics") or {}
        mc = (rc or {}).get("metrics") or {}
        pb, pc = primary(mb), primary(mc)
        if pb is None or pc is None or pb[0] != pc[0]:
            rows.append((g, rec["id"], "failed" if pb is None or pc is None else "mismatch", None, None, None))
            if pb is not None and pc is None:
                groups[g].append(float("inf"))  # a recording the candidate loses counts against it
            continue
        r = ratio(pb[1], pc[1], pb[2])
        groups[g].append(r)
        rows.append((g, rec["id"], pb[0], pb[1], pc[1], r, mb.get("gait_events_f1"), mc.get("gait_events_f1")))
    means = {}
    for g, rs in groups.items():
        if rs:
            means[g] = math.inf if math.inf in rs else math.exp(sum(math.log(x) for x in rs) / len(rs))
    overall = sum(means.values()) / len(means) if means else math.nan
    stops = [g for g, m in means.items() if m > STOP_GROUP]
    if not means:
        word = "no verdict: no recording with a primary error in both runs"
    elif overall <= ADOPT_MEAN and not stops:
        word = "adopt"
    else:
        reasons = [f"{g} ({means[g]:.3f} > {STOP_GROUP})" for g in stops]
        if overall > ADOPT_MEAN:
            reasons.insert(0, f"mean of the group means {overall:.3f} > {ADOPT_MEAN}")
        word = "do not adopt: " + "; ".join(reasons)
    return rows, means, {g: len(groups[g]) for g in means}, overall, word


def name(run):
    return run.get("method", "?")


def scan(manifest, base, candidates):
    """Every candidate's verdict on all recordings, by name, and the one the rule's mean chooses."""
    full = {name(c): verdict(manifest, base, c) for c in candidates}
    return full, min(candidates, key=lambda c: full[name(c)][3])


def loso(manifest, base, candidates):
    """[(source, choice without it, its means on the source, the all-data choice's)], all-data choice."""
    full, best_all = scan(manifest, base, candidates)
    out = []
    for src in dict.fromkeys(source for _, source in GROUPS):
        if not any(dict(GROUPS)[g] == src for g in full[name(best_all)][1]):
            continue
        without = {name(c): verdict(manifest, base, c, without=src)[3] for c in candidates}
        chosen = min(candidates, key=lambda c: without[name(c)])
        on_src = {g: m for g, m in full[name(chosen)][1].items() if dict(GROUPS)[g] == src}
        on_src_all = {g: m for g, m in full[name(best_all)][1].items() if dict(GROUPS)[g] == src}
        out.append((src, name(chosen), on_src, on_src_all))
    return out, name(best_all)


def loto(manifest, base, candidates, src):
    """[(group, recording, choice without it, its ratio so, its ratio under the all-data choice)],
    all-data choice."""
    full, best_all = scan(manifest, base, candidates)
    ratios = {n: {row[1]: row[5] for row in v[0] if row[3] is not None} for n, v in full.items()}
    out = []
    for rec in manifest["recordings"]:
        g = group_of(rec)
        if g is None or dict(GROUPS)[g] != src or rec["id"] not in ratios[name(best_all)]:
            continue
        without = {name(c): verdict(manifest, base, c, without_id=rec["id"])[3] for c in candidates}
        chosen = min(candidates, key=lambda c: without[name(c)])
        out.append((g, rec["id"], name(chosen), ratios[name(chosen)][rec["id"]], ratios[name(best_all)][rec["id"]]))
    return out, name(best_all)


def fmt(v, digits=3):
    return "-" if v is None else f"{v:.{digits}f}"


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("manifest")
    ap.add_argument("base")
    ap.add_argument("candidate", nargs="?")
    ap.add_argument("--loso", nargs="+", metavar="CANDIDATE", help="the runs of a scan (FILE#* for all of a file)")
    ap.add_argument("--loto", nargs="+", metavar=("SOURCE", "CANDIDATE"),
                    help="a scan's leave-one-trial-out figures on SOURCE's recordings")
    ap.add_argument("--without", help="leave this source out (vicon, xio, openshoe, microstrain, gaitmap, xsens)")
    ap.add_argument("--per-recording", action="store_true", help="print every recording's ratio too")
    ap.add_argument("--json", help="write the group means and the verdict to this file")
    a = ap.parse_args(argv)
    manifest = json.load(open(a.manifest))
    base = load_run(a.base)
    if a.loso:
        candidates = [run for spec in a.loso for run in load_runs(spec)]
        rows, chosen_all = loso(manifest, base, candidates)
        print(f"base: {base.get('method', '?')}; {len(candidates)} candidates; chosen on all: {chosen_all}")
        print(f"{'left out':<12} {'chosen without it':<56} {'on it (group: chosen without / chosen on all)'}")
        for src, chosen, on_src, on_all in rows:
            figures = ", ".join(f"{g} {on_src[g]:.3f} / {on_all[g]:.3f}" for g in on_src)
            print(f"{src:<12} {chosen:<56} {figures}")
        return 0
    if a.loto:
        if len(a.loto) < 2:
            ap.error("--loto SOURCE CANDIDATE...")
        candidates = [run for spec in a.loto[1:] for run in load_runs(spec)]
        rows, chosen_all = loto(manifest, base, candidates, a.loto[0])
        print(f"base: {base.get('method', '?')}; {len(candidates)} candidates; chosen on all: {chosen_all}")
        print(f"{'recording':<28} {'chosen without it':<56} {'ratio so':>8} {'on all':>8}")
        for _, rid, chosen, r, r_all in rows:
            print(f"{rid:<28} {chosen:<56} {r:>8.3f} {r_all:>8.3f}")
        for g, _ in GROUPS:
            rs = [(r, r_all) for gg, _, _, r, r_all in rows if gg == g]
            if rs:
                gm = math.exp(sum(math.log(r) for r, _ in rs) / len(rs))
                gm_all = math.exp(sum(math.log(r) for _, r in rs) / len(rs))
                print(f"{g}: geometric mean {gm:.3f} left out one by one, {gm_all:.3f} chosen on all ({len(rs)})")
        return 0
    if not a.candidate:
        ap.error("a CANDIDATE, --loso CANDIDATE... or --loto SOURCE CANDIDATE...")
    cand = load_run(a.candidate)
    rows, means, counts, overall, word = verdict(manifest, base, cand, a.without)
    print(f"base: {base.get('method', '?')}   candidate: {cand.get('method', '?')}")
    if a.per_recording:
        print(f"{'group':<24} {'recording':<28} {'metric':<20} {'base':>8} {'cand':>8} {'ratio':>6} {'F1 b':>6} {'F1 c':>6}")
        for row in rows:
            if row[3] is None:
                print(f"{row[0]:<24} {row[1]:<28} {row[2]}")
            else:
                print(f"{row[0]:<24} {row[1]:<28} {row[2]:<20} {row[3]:>8.3f} {row[4]:>8.3f} {row[5]:>6.3f}"
                      f" {fmt(row[6]):>6} {fmt(row[7]):>6}")
        print()
    print(f"{'group':<24} {'source':<12} {'n':>3} {'geometric mean of cand/base':>28}")
    for g, src in GROUPS:
        if g in means:
            print(f"{g:<24} {src:<12} {counts[g]:>3} {means[g]:>28.3f}")
    print(f"{'mean of the groups':<24} {'':<12} {'':>3} {overall:>28.3f}")
    print(f"verdict: {word}")
    if a.json:
        json.dump({"base": base.get("method"), "candidate": cand.get("method"), "groups": means,
                   "mean": overall, "verdict": word}, open(a.json, "w"), indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
