#!/usr/bin/env bash
# The README's two commands:
#   scripts/setup.sh run    install what is missing, build, fly the paper's experiments in simulation
#   scripts/setup.sh test   install what is missing, build (warnings are errors), run every test
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mode=${1:-run}
jobs=${MAVSTACK_JOBS:-2}

bash "$root/scripts/install-deps.sh"

build=$root/build
case $mode in
  run)
    cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMAVSTACK_WERROR=OFF
    cmake --build "$build" -j "$jobs"
    # The main job: the paper's experiments flown by the whole stack against the simulator, one process
    # per component, lockstep; prints per phase the tracking error of ground truth against the reference,
    # leaves the recording (MCAP, opens in Foxglove) in build/paper.mcap and the flight report computed
    # from that recording alone (tables, plots, index.html) in build/paper_report/.
    "$build/bin/mav" fly "$root/deploy/scenarios/paper.yaml" --record "$build/paper.mcap"
    exec "$build/bin/mav" report "$build/paper.mcap" --out "$build/paper_report"
    ;;
  test)
    cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMAVSTACK_WERROR=ON
    cmake --build "$build" -j "$jobs"
    cd "$build"
    ctest -j "$jobs" --output-on-failure --timeout 300
    # Then the sanitizer builds (clang-14, scripts/sanitizers.sh): by default what fits the CI budget, the
    # components' own tests and the libFuzzer harnesses under ASan+UBSan, the DDS and runtime libraries'
    # tests under TSan. MAVSTACK_SANITIZERS=all|asan|tsan|none picks another set.
    if [[ ${MAVSTACK_SANITIZERS:-ci} != none ]]; then
      bash "$root/scripts/sanitizers.sh" "${MAVSTACK_SANITIZERS:-ci}"
    fi
    ;;
  *)
    echo "usage: $0 run|test" >&2
    exit 2
    ;;
esac
