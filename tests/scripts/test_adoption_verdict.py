#!/usr/bin/env python3
"""scripts/adoption-verdict.py on made-up eval results: the group means and the verdict words."""
import importlib.util
import math
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
spec = importlib.util.spec_from_file_location("verdict", ROOT / "scripts" / "adoption-verdict.py")
v = importlib.util.module_from_spec(spec)
spec.loader.exec_module(v)

MANIFEST = {"recordings": [
    {"id": "walk", "format": "pyshoe-mat", "path": "vicon/2017-11-22-11-22-03.mat"},
    {"id": "run", "format": "pyshoe-mat", "path": "vicon/2017-11-27-11-11-24.mat"},
    {"id": "crawl", "format": "pyshoe-mat", "path": "vicon/2018-02-09-11-00-00.mat"},
    {"id": "loop", "format": "openshoe-txt", "path": "openshoe/x.txt"},
    {"id": "steps", "format": "xsens-txt", "path": "xsens/x.txt"},
    {"id": "other", "format": "unknown-format", "path": "x"},
]}


def run(name, walk, run_, crawl, loop, strides):
    return {"method": name, "recordings": [
        {"id": "walk", "metrics": {"armse_2d_m": walk}},
        {"id": "run", "metrics": {"armse_2d_m": run_}},
        {"id": "crawl", "metrics": {"armse_2d_m": crawl}},
        {"id": "loop", "metrics": {"return_error_3d_m": loop}},
        {"id": "steps", "metrics": {"strides_true": 10, "strides_detected": strides}},
        {"id": "other", "metrics": {"armse_2d_m": 1.0}},
    ]}


failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


base = run("base", 0.10, 0.10, 0.10, 0.20, 10)
# Better everywhere: adopt.
rows, means, counts, overall, word = v.verdict(MANIFEST, base, run("c", 0.08, 0.09, 0.10, 0.10, 10))
check(abs(means["Vicon walks"] - 0.8) < 1e-9, f"walks mean {means['Vicon walks']}")
check(abs(means["OpenShoe loops"] - 0.5) < 1e-9, f"loops mean {means['OpenShoe loops']}")
check(means["Xsens"] == 1.0, "equal stride counts give 1")
check("Vicon other motions" in means and "x-io loops" not in means, "groups without recordings are left out")
check(sum(counts.values()) == 5, "the unknown format is in no group")
check(abs(overall - (0.8 + 0.9 + 1.0 + 0.5 + 1.0) / 5) < 1e-9, f"overall {overall}")
check(word == "adopt", word)
# Much better on average but one group worse by more than 5 %: that group stops it.
rows, means, counts, overall, word = v.verdict(MANIFEST, base, run("c", 0.05, 0.05, 0.05, 0.22, 10))
check(overall <= 0.95 and word.startswith("do not adopt") and "OpenShoe loops" in word, word)
# Leaving that source out: adopt.
word_loso = v.verdict(MANIFEST, base, run("c", 0.05, 0.05, 0.05, 0.22, 10), without="openshoe")[4]
check(word_loso == "adopt", word_loso)
# A stride more: (1 + 1) / (1 + 0) = 2.
means = v.verdict(MANIFEST, base, run("c", 0.1, 0.1, 0.1, 0.2, 11))[1]
check(means["Xsens"] == 2.0, f"count ratio {means['Xsens']}")
# No group above 1.05 but the mean not low enough: the mean stops it.
word = v.verdict(MANIFEST, base, run("c", 0.099, 0.099, 0.099, 0.199, 10))[4]
check(word.startswith("do not adopt: mean of the group means"), word)
# A recording the candidate fails on counts as infinitely worse.
failed = run("c", 0.05, 0.05, 0.05, 0.1, 10)
failed["recordings"][0]["metrics"] = {}
means, word = v.verdict(MANIFEST, base, failed)[1], v.verdict(MANIFEST, base, failed)[4]
check(math.isinf(means["Vicon walks"]) and "Vicon walks" in word, word)
# Leave-one-trial-out: each Vicon trial's ratio under the candidate chosen without it. A gains
# on the walk only, B on the run only; A wins on all, B once the walk is left out.
a, b = run("A", 0.05, 0.10, 0.10, 0.20, 10), run("B", 0.10, 0.06, 0.10, 0.20, 10)
rows, chosen_all = v.loto(MANIFEST, base, [a, b], "vicon")
got = {rid: (chosen, round(r, 9), round(r_all, 9)) for _, rid, chosen, r, r_all in rows}
check(chosen_all == "A", chosen_all)
check(got == {"walk": ("B", 1.0, 0.5), "run": ("A", 1.0, 1.0), "crawl": ("A", 1.0, 1.0)}, f"loto {got}")
check(v.loto(MANIFEST, base, [a, b], "openshoe")[0][0][1] == "loop", "a source's own recordings only")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("adoption verdict: all checks passed")
