#!/usr/bin/env bash
# Longer fuzzing than ctest's: each harness of tests/fuzz for SECONDS (default 600), corpora kept in
# build-fuzz/tests/fuzz/work/<target>/corpus between runs. Configures and builds the clang fuzz build
# (ASan + UBSan, as docs/ROBUSTNESS.md says) in build-fuzz/ if it is not there; prints per target the
# executions, coverage and findings, and exits 1 if any target found something.
# usage: scripts/fuzz.sh [SECONDS] [TARGET...]   e.g. scripts/fuzz.sh 3600 fuzz_mcap fuzz_cdr
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
((${#targets[@]} > 0)) || targets=(fuzz_config fuzz_mcap fuzz_cdr fuzz_trajectory fuzz_allocator)
build=${MAVSTACK_FUZZ_BUILD:-build-fuzz}
sanitize='-fsanitize=address,undefined -fno-sanitize-recover=undefined'
if [[ ! -f $build/CMakeCache.txt ]]; then
  CC=clang-14 CXX=clang++-14 cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMAVSTACK_FUZZ=ON \
    -DMAVSTACK_WERROR=ON -DMAVSTACK_BUILD_BENCHMARKS=OFF "-DCMAKE_C_FLAGS=$sanitize" "-DCMAKE_CXX_FLAGS=$sanitize"
fi
cmake --build "$build" -j2 --target fuzz_seeds "${targets[@]}"
dir=$build/tests/fuzz
"$dir/fuzz_seeds" "$PWD" "$dir/seeds"
failed=()
for t in "${targets[@]}"; do
  echo "== $t: $seconds s"
  MAVSTACK_FUZZ_SEED=${MAVSTACK_FUZZ_SEED:-0} tests/fuzz/run_fuzz.sh "$dir/$t" "$seconds" "$dir/work/$t" "$dir/seeds/$t" tests/fuzz/regressions/$t || failed+=("$t")
done
if ((${#failed[@]} > 0)); then
  echo "fuzz.sh: findings in ${failed[*]} (inputs in $dir/work/<target>/)"
  exit 1
fi
echo "fuzz.sh: ${#targets[@]} targets, $seconds s each, no findings"
