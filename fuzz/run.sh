#!/usr/bin/env bash
# Runs every fuzz target (or those named) for a set time, one after the other, each on its
# own corpus grown from the seeds footnav_fuzz_seeds writes. Prints executions, corpus size
# and findings per target; exits non-zero if any target found a crash, leak or timeout.
# Usage: fuzz/run.sh <build-dir> <seconds-per-target> [target ...]
set -uo pipefail
build=${1:?build folder (cmake --preset fuzz)}
seconds=${2:-60}
shift 2 || true
bin="$build/fuzz"
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(fuzz_tracker)
  for f in footnav_csv xio_ngimu_csv ximu_csv pyshoe_mat microstrain_csv openshoe_txt \
    gaitmap_csv xsens_txt generic_csv auto; do targets+=("fuzz_read_$f"); done
fi
"$bin/footnav_fuzz_seeds" "$build/fuzz-seeds" > /dev/null || exit 1
mkdir -p "$build/fuzz-artifacts" "$build/fuzz-logs"
failed=0
printf '%-26s %8s %10s %8s %s\n' target seconds execs corpus result
for t in "${targets[@]}"; do
  case "$t" in
    fuzz_tracker) seed=tracker ;;
    fuzz_read_*) seed=${t#fuzz_read_}; seed=${seed//_/-} ;;
    *) echo "unknown target $t" >&2; exit 2 ;;
  esac
  corpus="$build/fuzz-corpus/$t"
  mkdir -p "$corpus"
  cp -n "$build/fuzz-seeds/$seed"/* "$corpus"/ 2> /dev/null
  log="$build/fuzz-logs/$t.log"
  "$bin/$t" "$corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -artifact_prefix="$build/fuzz-artifacts/$t-" -print_final_stats=1 > "$log" 2>&1
  rc=$?
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1)
  result="ok"
  if [ $rc -ne 0 ]; then
    result="FINDING (see $log and $build/fuzz-artifacts/$t-*)"
    failed=1
  fi
  printf '%-26s %8s %10s %8s %s\n' "$t" "$seconds" "${execs:-?}" "$(ls "$corpus" | wc -l)" "$result"
done
exit $failed
