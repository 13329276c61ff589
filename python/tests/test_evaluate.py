"""footnav.evaluate returns the document of `footnav eval --json`."""

import json
import subprocess

import pytest

import footnav


def test_evaluate_matches_cli(data_dir, footnav_bin, tmp_path):
    # Two recordings of the shared manifest keep the test short.
    full = json.loads((data_dir / "manifest.json").read_text())
    keep = [r for r in full["recordings"] if r["id"] in ("xio-short-walk", "openshoe-44")]
    if not keep:
        keep = full["recordings"][:2]
    for r in keep:
        r["path"] = str(data_dir / r["path"])
        for t in r.get("truth", []):
            if "path" in t:
                t["path"] = str(data_dir / t["path"])
    manifest = tmp_path / "manifest.json"
    manifest.write_text(json.dumps({"schema": full["schema"], "recordings": keep}))
    out = tmp_path / "eval.json"
    subprocess.run([footnav_bin, "eval", "--manifest", str(manifest), "--method", "paper",
                    "--json", str(out)], check=False, capture_output=True, timeout=300)
    cli = json.loads(out.read_text())
    doc = footnav.evaluate(str(manifest), method="paper", jobs=1)
    assert doc == cli
    assert [r["id"] for r in doc["recordings"]] == [r["id"] for r in keep]
    assert any(r["metrics"] for r in doc["recordings"])
