"""`pip install` as a user does it, checked against the command line: a fresh virtual
environment (with the system's site packages, for numpy), a wheel built from a copy of the
source tree by `python -m build --wheel --no-isolation`, installed with pip, imported from a
folder outside the source tree; its tracking of a shared recording with the default method must
give the summary `footnav track` gives.

Exit 0: passed; 77: skipped (no shared recordings); anything else: failed."""

import argparse
import json
import os
import pathlib
import shutil
import subprocess
import sys
import time

SKIP = 77
RECORDING = "xio-gait-tracking/short_walk.csv"

# Run by the venv's interpreter from an empty folder: the installed package, default method.
PROBE = r"""
import json, pathlib, sys
import footnav
rec = footnav.read(sys.argv[1])
res = footnav.track(rec.t, rec.accel, rec.gyro, rec.mag)
pkg = pathlib.Path(footnav.__file__).parent
cohort = footnav.cohort([sys.argv[1]], scheduler="sync", frames=False)
print(json.dumps({"file": footnav.__file__, "default_method": footnav.DEFAULT_METHOD,
                  "files": sorted(p.name for p in pkg.iterdir()), "summary": res.summary,
                  "cohort_steps": int(cohort.summaries["steps"][0]),
                  "cohort_strides": len(cohort.strides["step"])}))
"""


def fail(message):
    print(f"FAIL: {message}", flush=True)
    sys.exit(1)


def run(cmd, what, **kw):
    start = time.monotonic()
    p = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, **kw)
    if p.returncode != 0:
        print(p.stdout[-4000:], p.stderr[-4000:], sep="\n")
        fail(f"{what} exited {p.returncode}: {' '.join(map(str, cmd))}")
    print(f"{what}: {time.monotonic() - start:.1f} s", flush=True)
    return p.stdout


def copy_source(source, dest):
    """The source tree less build folders (any with a CMakeCache.txt), VCS data and packaging
    output, so that building it writes nothing into the real tree."""
    def ignore(folder, names):
        skip = {n for n in names if n in (".git", "__pycache__", "dist") or n.endswith(".egg-info")}
        skip |= {n for n in names if (pathlib.Path(folder) / n / "CMakeCache.txt").exists()}
        if pathlib.Path(folder) == source:
            skip |= {n for n in names if n.startswith("build") or n == "out"}
        return skip

    if dest.exists():
        shutil.rmtree(dest)
    shutil.copytree(source, dest, ignore=ignore)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--source", type=pathlib.Path, required=True)
    ap.add_argument("--work", type=pathlib.Path, required=True, help="scratch folder (emptied)")
    ap.add_argument("--cli", type=pathlib.Path, required=True, help="the build's footnav binary")
    ap.add_argument("--data", type=pathlib.Path, required=True, help="the shared datasets folder")
    a = ap.parse_args()
    data = pathlib.Path(os.environ.get("FOOTNAV_DATA") or a.data)  # as the other tests: the variable wins
    recording = data / RECORDING
    if not recording.is_file():
        print(f"SKIP: shared recording {recording} not found (set FOOTNAV_DATA)")
        return SKIP
    source, work = a.source.resolve(), a.work.resolve()
    # The copy leaves build folders out; a scratch folder elsewhere in the tree would copy itself.
    within = [p for p in work.parents if p == source or source in p.parents]
    if work == source or (within and not any((p / "CMakeCache.txt").exists() for p in within)):
        fail(f"--work {work} must be outside the source tree or inside a build folder")

    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
    env["PYTHONNOUSERSITE"] = "1"
    env.setdefault("CMAKE_BUILD_PARALLEL_LEVEL", "2")
    work.mkdir(parents=True, exist_ok=True)
    total = time.monotonic()

    copy_source(source, work / "src")
    venv = work / "venv"
    if venv.exists():
        shutil.rmtree(venv)
    run([sys.executable, "-m", "venv", "--system-site-packages", venv], "venv", env=env)
    py = venv / "bin" / "python"
    dist = work / "dist"
    if dist.exists():
        shutil.rmtree(dist)
    run([py, "-m", "build", "--wheel", "--no-isolation", "--outdir", dist, work / "src"], "wheel build", env=env)
    wheels = list(dist.glob("footnav-*.whl"))
    if len(wheels) != 1:
        fail(f"{dist}: expected one footnav wheel, found {[w.name for w in wheels]}")
    run([py, "-m", "pip", "install", "--no-index", "--disable-pip-version-check", wheels[0]], "pip install", env=env)

    outside = work / "elsewhere"
    outside.mkdir(exist_ok=True)
    probe = json.loads(run([py, "-c", PROBE, recording], "import and track", env=env, cwd=outside))
    cli_json = outside / "summary.json"
    run([a.cli, "track", recording, "--summary", cli_json, "-q"], "footnav track (build)", env=env)
    cli = json.loads(cli_json.read_text())
    venv_json = outside / "venv_summary.json"
    run([venv / "bin" / "footnav", "track", recording, "--summary", venv_json, "-q"], "footnav track (venv)",
        env=env, cwd=outside)
    venv_cli = json.loads(venv_json.read_text())

    site = venv.resolve()
    if site not in pathlib.Path(probe["file"]).resolve().parents:
        fail(f"footnav was imported from {probe['file']}, not from the venv {site}")
    for f in ("__init__.py", "_core.pyi", "py.typed", "bin"):
        if f not in probe["files"]:
            fail(f"the installed package has no {f}: {probe['files']}")
    s = probe["summary"]
    if not (s["method"] == cli["method"] == probe["default_method"]):
        fail(f"default methods differ: footnav.track {s['method']}, footnav track {cli['method']}, "
             f"DEFAULT_METHOD {probe['default_method']}")
    for key in ("samples", "steps"):
        if s[key] != cli[key]:
            fail(f"{key}: footnav.track {s[key]}, footnav track {cli[key]}")
    for key in ("distance_2d_m", "duration_s", "return_error_2d_m", "return_error_3d_m"):
        if abs(s[key] - cli[key]) > 1e-9:
            fail(f"{key}: footnav.track {s[key]!r}, footnav track {cli[key]!r}")
    if max(abs(p - q) for p, q in zip(s["final_position_m"], cli["final_position_m"])) > 1e-9:
        fail(f"final position: footnav.track {s['final_position_m']}, footnav track {cli['final_position_m']}")
    if not (probe["cohort_steps"] == probe["cohort_strides"] == cli["steps"]):
        fail(f"footnav.cohort: {probe['cohort_steps']} steps, {probe['cohort_strides']} stride rows, "
             f"footnav track {cli['steps']}")
    drop = ("input",)
    if {k: v for k, v in venv_cli.items() if k not in drop} != {k: v for k, v in cli.items() if k not in drop}:
        fail("the venv's `footnav track` summary differs from the build's")
    print(f"passed: {s['steps']} steps, final position {s['final_position_m']} m, method {s['method']}; "
          f"{time.monotonic() - total:.1f} s in all")
    return 0


if __name__ == "__main__":
    sys.exit(main())
