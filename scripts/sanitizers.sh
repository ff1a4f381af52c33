#!/usr/bin/env bash
# Sanitizer builds of mavstack with clang-14, run by `scripts/setup.sh test` after the normal suite:
#   asan   build-asan: the whole suite with address,undefined; every test but those labelled `timing`
#   tsan   build-tsan: the DDS, runtime and cross-component thread tests with thread (ctest label `tsan`)
#   all    both
#   ci     what `scripts/setup.sh test`, and so CI, runs in its time budget: in one address,undefined build
#          with the libFuzzer harnesses, every test defined under components/ and sim/ (the components'
#          own tests) and the harnesses (MAVSTACK_FUZZ_SECONDS each); under thread, the DDS and runtime
#          libraries' own tests. `all` (the whole suite) is for a machine with an hour to spare.
# Any report fails the run: ASan/LSan/UBSan/TSan halt the process with a non-zero exit, so the test fails.
# Suppressions (tests/sanitizers/*.supp) name frames of third-party libraries only, each with its reason.
# MAVSTACK_ASAN_CMAKE_ARGS / MAVSTACK_TSAN_CMAKE_ARGS: extra cmake options for a build (e.g. the fuzz
# harnesses: -DMAVSTACK_FUZZ=ON); MAVSTACK_ASAN_CTEST_ARGS: extra ctest selection for the asan run.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mode=${1:-ci}
jobs=${MAVSTACK_JOBS:-2}
supp=$root/tests/sanitizers

# -O1 and line tables only: the usual sanitizer setting, half the compile time of -O2 -g with the same
# reports (file:line in every frame). Benchmarks are not built: their smoke tests are timing runs.
common=(-DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo
        "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG"
        "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG"
        -DMAVSTACK_WERROR=ON -DMAVSTACK_BUILD_BENCHMARKS=OFF)
read -r -a asan_extra <<< "${MAVSTACK_ASAN_CMAKE_ARGS:-}"
read -r -a tsan_extra <<< "${MAVSTACK_TSAN_CMAKE_ARGS:-}"
read -r -a asan_ctest_extra <<< "${MAVSTACK_ASAN_CTEST_ARGS:-}"

# What TSan builds: the executables of the tests labelled `tsan` (and the peers they start). A `tsan`
# test whose executable is missing here is caught below (ctest would list it as *_NOT_BUILT, unlabelled).
tsan_targets=(dds_test runtime_test supervisor_test dds_runtime_test roundtrip_test echo_peer
              control_nodes_test lockstep_fallback_test estimator_node_test plant_node_test
              trajectory_service_test sysid_node_test observer_match_test observer_peer)

stage() { echo "== sanitizers: $* ($(date +%T))"; }

run_asan() {
  local build=$root/build-asan
  stage "asan: configure"
  cmake -S "$root" -B "$build" "${common[@]}" -DMAVSTACK_SANITIZE=address,undefined "${asan_extra[@]}"
  stage "asan: build"
  cmake --build "$build" -j "$jobs"
  stage "asan: test"
  asan_environment
  (cd "$build" && ctest -j "$jobs" --output-on-failure --timeout 600 -LE timing "${asan_ctest_extra[@]}")
  unset ASAN_OPTIONS LSAN_OPTIONS UBSAN_OPTIONS
}

asan_environment() {
  # detect_leaks: a leak fails its test like any other report. new_delete_type_mismatch=0: Fast DDS 2.9
  # deletes its StatisticsReaderImpl (64 bytes) through a 56-byte base in ~RTPSReader, in every participant's
  # teardown, both frames inside libfastrtps; ASan has no suppression by frame for this check, so it is off
  # (-Wdelete-non-virtual-dtor, part of -Wall -Werror, guards our own code against the same mistake).
  export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0:print_stacktrace=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1:new_delete_type_mismatch=0"
  export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$supp/ubsan.supp"
}

run_ci() {
  local build=$root/build-asan
  stage "ci asan: configure (with the fuzz harnesses)"
  # Each harness replays its regression inputs and seeds, then fuzzes MAVSTACK_FUZZ_SECONDS (60) from a fixed
  # seed. A timed run reaches further on a faster machine, so a finding can depend on the machine: its input
  # is kept as build-asan/tests/fuzz/work/<target>/crash-* and printed with the failure.
  cmake -S "$root" -B "$build" "${common[@]}" -DMAVSTACK_SANITIZE=address,undefined -DMAVSTACK_FUZZ=ON \
    -DMAVSTACK_FUZZ_SECONDS="${MAVSTACK_FUZZ_SECONDS:-60}" "${asan_extra[@]}"
  stage "ci asan: build components/, sim/, tests/fuzz/ and mav"
  cmake --build "$build" -j "$jobs" --target mav
  local dir
  for dir in components sim tests/fuzz; do make -C "$build/$dir" -j "$jobs" --no-print-directory all; done
  stage "ci asan: test"
  asan_environment
  for dir in components sim tests/fuzz; do
    (cd "$build/$dir" && ctest -j "$jobs" --output-on-failure --timeout 600 -LE timing)
  done
  unset ASAN_OPTIONS LSAN_OPTIONS UBSAN_OPTIONS
  build=$root/build-tsan
  stage "ci tsan: configure"
  cmake -S "$root" -B "$build" "${common[@]}" -DMAVSTACK_SANITIZE=thread "${tsan_extra[@]}"
  stage "ci tsan: build components/dds, components/runtime"
  for dir in components/dds components/runtime; do make -C "$build/$dir" -j "$jobs" --no-print-directory all; done
  stage "ci tsan: test"
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:history_size=4:suppressions=$supp/tsan.supp"
  for dir in components/dds components/runtime; do
    (cd "$build/$dir" && ctest -j "$jobs" --output-on-failure --timeout 600 -LE timing)
  done
  unset TSAN_OPTIONS
}

run_tsan() {
  local build=$root/build-tsan
  stage "tsan: configure"
  cmake -S "$root" -B "$build" "${common[@]}" -DMAVSTACK_SANITIZE=thread "${tsan_extra[@]}"
  stage "tsan: build (${tsan_targets[*]})"
  cmake --build "$build" -j "$jobs" --target "${tsan_targets[@]}"
  stage "tsan: test"
  if (cd "$build" && ctest -N | grep -q _NOT_BUILT); then
    local missing
    missing=$(cd "$build" && ctest -N | grep -o '[a-z_]*_NOT_BUILT' | sed 's/_NOT_BUILT//' | sort -u)
    for t in $missing; do
      grep -q "gtest_discover_tests($t .*tsan" -r "$root" --include=CMakeLists.txt \
        && { echo "sanitizers: $t is labelled tsan but not in tsan_targets" >&2; exit 1; }
    done
  fi
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:history_size=4:suppressions=$supp/tsan.supp"
  (cd "$build" && ctest -j "$jobs" --output-on-failure --timeout 600 -L tsan)
  unset TSAN_OPTIONS
}

case $mode in
  asan) run_asan ;;
  tsan) run_tsan ;;
  all) run_asan; run_tsan ;;
  ci) run_ci ;;
  *) echo "usage: $0 [asan|tsan|all|ci]" >&2; exit 2 ;;
esac
stage "$mode: clean"
