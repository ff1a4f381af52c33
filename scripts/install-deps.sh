#!/usr/bin/env bash
# Installs whatever mavstack needs that is missing, from Debian 12 packages only. Idempotent: a machine
# that has everything installs nothing and touches no network.
set -euo pipefail

packages=(
  build-essential cmake ccache git pkg-config
  libfastrtps-dev libfastcdr-dev fastddsgen        # Fast DDS 2.9 and its IDL generator
  cyclonedds-dev cyclonedds-tools                  # Cyclone DDS 0.10 (idlc; recorder, interop tests)
  libeigen3-dev libyaml-cpp-dev
  libzstd-dev liblz4-dev                           # the recorder's compressed MCAP chunks
  zstd lz4                                         # their CLIs: tests/support/mcap_messages.py decompresses with them
  libgtest-dev libgmock-dev libbenchmark-dev
  iproute2                                         # ip netns for the network tests
  python3                                          # checkers of some CLI tests
  python3-yaml                                     # scripts/latency_chain_bench.py reads deployment files
  gnuplot-nox                                      # plots of `mav report`
  clang-14 libfuzzer-14-dev libclang-rt-14-dev     # scripts/sanitizers.sh: libFuzzer harnesses, ASan+UBSan, TSan
)
command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo=()
[[ $(id -u) -eq 0 ]] || sudo=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
