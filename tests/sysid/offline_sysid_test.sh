#!/usr/bin/env bash
# `mav sysid FILE.mcap` on a recording of the simulated excitation gives exactly the estimates of the
# in-process run on the same samples, and each k is within 3 % of the value implied by the vehicle's
# physical parameters (Eqs. 16-18).
set -u
mav=$1
vehicle=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
"$mav" sysid --simulate "$vehicle" --record-samples "$tmp/excite.mcap" >"$tmp/sim.txt" 2>&1 || { cat "$tmp/sim.txt"; fail=1; }
"$mav" sysid "$tmp/excite.mcap" --vehicle "$vehicle" --output "$tmp/identified.yaml" >"$tmp/off.txt" 2>&1 || { cat "$tmp/off.txt"; fail=1; }
if ! diff <(grep "^k_" "$tmp/off.txt" | head -4) <(grep "^k_" "$tmp/sim.txt" | head -4); then
  echo "FAIL: offline estimates differ from the in-process ones"; fail=1
fi
while read -r name truth error; do
  awk -v e="$error" 'BEGIN { exit !(e < 3.0 && e > -3.0) }' || { echo "FAIL: $name error $error % vs truth $truth"; fail=1; }
done < <(sed -nE 's/^(k_[a-zA-Z]+) +truth ([0-9.e+-]+) .*error ([+-][0-9.]+) %.*/\1 \2 \3/p' "$tmp/sim.txt")
[[ $(grep -c "truth" "$tmp/sim.txt") -ge 4 ]] || { echo "FAIL: no truth comparison printed"; fail=1; }
"$mav" check "$tmp/identified.yaml" >/dev/null || { echo "FAIL: the identified vehicle file does not load"; fail=1; }
cat "$tmp/off.txt"
if ((fail)); then echo "0 passed, 1 failed"; exit 1; fi
echo "1 passed, 0 failed"
