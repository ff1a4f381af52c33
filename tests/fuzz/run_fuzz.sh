#!/usr/bin/env bash
# Runs one libFuzzer harness: first once over every committed regression input, then fuzzing for SECONDS from
# the seeds and the corpus kept in WORK (--fresh: the corpus starts again from the seeds). Fails on any crash,
# leak, timeout (30 s per input: wall time, and CI shares 2 cores) or out-of-memory (2 GB); the input is kept in WORK/ as crash-*, leak-*, ...
# usage: run_fuzz.sh HARNESS SECONDS WORK SEEDS REGRESSIONS [--fresh]
set -euo pipefail
harness=$1 seconds=$2 work=$3 seeds=$4 regressions=$5
fresh=${6:-}
name=$(basename "$harness")
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
options=(-timeout=30 -rss_limit_mb=2048 -malloc_limit_mb=2048 -detect_leaks=1 -print_final_stats=1)

shopt -s nullglob
inputs=("$regressions"/*)
replay=()
for f in "${inputs[@]}"; do [[ -f $f && $(basename "$f") != README.md ]] && replay+=("$f"); done
if ((${#replay[@]} > 0)); then
  echo "$name: ${#replay[@]} regression inputs"
  "$harness" "${options[@]}" "${replay[@]}" >"$work.regressions.log" 2>&1 || {
    cat "$work.regressions.log"; echo "$name: a regression input fails"; exit 1; }
fi

[[ $fresh == --fresh ]] && rm -rf "$work"
mkdir -p "$work/corpus"
[[ -d $seeds ]] && cp -n "$seeds"/* "$work/corpus/" 2>/dev/null || true
log=$work/fuzz.log
status=0
# SECONDS 0: run every seed once (-runs=0), no mutation: what CI does (scripts/sanitizers.sh ci).
((seconds > 0)) && budget=(-max_total_time="$seconds") || budget=(-runs=0)
# Seeded (MAVSTACK_FUZZ_SEED, default fixed): ctest explores the same inputs on every run, so a CI result can be
# reproduced; scripts/fuzz.sh passes a random seed to explore further.
"$harness" "${options[@]}" -seed="${MAVSTACK_FUZZ_SEED:-20130503}" "${budget[@]}" -artifact_prefix="$work/" \
  "$work/corpus" >"$log" 2>&1 || status=$?
grep -E '^#[0-9]+[[:space:]]+DONE|^stat::number_of_executed_units|^stat::peak_rss_mb|^Done' "$log" || true
findings=("$work"/crash-* "$work"/leak-* "$work"/timeout-* "$work"/oom-* "$work"/slow-unit-*)
if ((status != 0)); then
  tail -n 60 "$log"
  echo "$name: FAILED (exit $status); findings: ${findings[*]:-none}"
  # The bytes too (base64, up to 4 KB each): a CI machine's work folder is gone with it.
  for f in "${findings[@]}"; do
    (($(stat -c %s "$f") <= 4096)) && { echo "$(basename "$f") (base64 -d to restore):"; base64 -w 0 "$f"; echo; }
  done
  exit 1
fi
echo "$name: ${seconds} s, no findings; corpus $(ls "$work/corpus" | wc -l) inputs"
