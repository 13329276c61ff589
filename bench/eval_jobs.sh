#!/usr/bin/env bash
# footnav eval --jobs: the manifest run with one job and with N must give identical JSON, and
# N jobs should be faster (docs/performance.md). Usage: bench/eval_jobs.sh FOOTNAV MANIFEST [N] [METHOD]
set -euo pipefail
bin=${1:?usage: eval_jobs.sh FOOTNAV MANIFEST [N] [METHOD]}
manifest=${2:?usage: eval_jobs.sh FOOTNAV MANIFEST [N] [METHOD]}
jobs=${3:-2}
method=${4:-eskf}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {  # jobs -> prints wall seconds
  local start end
  start=$(date +%s.%N)
  "$bin" eval --manifest "$manifest" --method "$method" --jobs "$1" --json "$out/jobs$1.json" > /dev/null
  end=$(date +%s.%N)
  echo "$end - $start" | bc
}
t1=$(run 1)
tn=$(run "$jobs")
echo "eval --jobs 1: ${t1} s, --jobs ${jobs}: ${tn} s, speed-up $(echo "scale=2; $t1 / $tn" | bc)"
if cmp -s "$out/jobs1.json" "$out/jobs$jobs.json"; then
  echo "JSON identical"
else
  echo "JSON differs between --jobs 1 and --jobs $jobs" >&2
  diff "$out/jobs1.json" "$out/jobs$jobs.json" | head -20 >&2
  exit 1
fi
