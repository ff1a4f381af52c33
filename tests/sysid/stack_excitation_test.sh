#!/usr/bin/env bash
# Parameter identification from an excitation flown through the DDS stack and recorded:
# `mav fly deploy/scenarios/excitation_flight.yaml --record` (the `excitation` component adds the rate
# chirps and thrust sine to the outer loop's commands), then `mav report --vehicle` identifies k on the
# recorded excitation phase and plots the convergence. Checks: every k within 3 % of the value implied by
# the vehicle's physical parameters (Eqs. 16-18) and the truth inside 3 sigma at the end; the convergence
# plot is on the report page; and the fast trajectory flown with the identified k (allocator) tracks within
# 10 % of the RMS flown with the true parameters.
# stack_excitation_test.sh MAV SOURCE_DIR DOMAIN
set -u
mav=$1 src=$2 domain=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
vehicle=$src/deploy/vehicles/firefly.yaml
"$mav" fly "$src/deploy/scenarios/excitation_flight.yaml" --record "$tmp/exc.mcap" --domain "$domain" >"$tmp/fly.txt" 2>&1 \
  || { tail -30 "$tmp/fly.txt"; echo "FAIL: the excitation flight"; exit 1; }
"$mav" report "$tmp/exc.mcap" --vehicle "$vehicle" --out "$tmp/report" >"$tmp/report.txt" 2>&1 \
  || { tail -30 "$tmp/report.txt"; echo "FAIL: mav report --vehicle"; fail=1; }
cat "$tmp/report/sysid.txt"
n=0
while read -r name error sigmas; do
  n=$((n + 1))
  awk -v e="$error" -v s="$sigmas" 'BEGIN { exit !(e < 3.0 && e > -3.0 && s < 3.0) }' \
    || { echo "FAIL: $name error $error % ($sigmas sigma)"; fail=1; }
done < <(sed -nE 's/^(k_[a-zA-Z]+) +truth .*error ([+-][0-9.]+) % \(([0-9.]+) sigma\)/\1 \2 \3/p' "$tmp/report/sysid.txt")
((n == 4)) || { echo "FAIL: $n of 4 estimates compared with the truth"; fail=1; }
[[ -s $tmp/report/sysid_convergence.png ]] && grep -q 'sysid_convergence.png' "$tmp/report/index.html" \
  || { echo "FAIL: no convergence plot on the report page"; fail=1; }

# The fast trajectory with the true and with the identified k in the allocator (composed, lockstep).
for which in true identified; do
  set_line=""
  [[ $which == identified ]] && set_line="  set: [\"allocator.vehicle=$tmp/report/identified_vehicle.yaml\"]"
  cat >"$tmp/fast_$which.yaml" <<YAML
scenario:
  name: fast_$which
  deployment: $src/deploy/deployments/sim_composed.yaml
  timeout_s: 200
$set_line
phases:
  - {name: takeoff, trajectory: $src/deploy/trajectories/takeoff.yaml, settle_s: 1.0}
  - {name: fast, trajectory: $src/deploy/trajectories/fast_3d.yaml, settle_s: 0.5}
YAML
  "$mav" fly "$tmp/fast_$which.yaml" --json --domain "$domain" >"$tmp/fast_$which.json" 2>"$tmp/fast_$which.err" \
    || { tail -20 "$tmp/fast_$which.err"; echo "FAIL: fast flight with the $which k"; fail=1; }
done
python3 - "$tmp/fast_true.json" "$tmp/fast_identified.json" <<'PY' || fail=1
import json, sys
rms = [next(p["rms_m"] for p in json.load(open(f))["phases"] if p["name"] == "fast") for f in sys.argv[1:3]]
ok = rms[1] <= 1.10 * rms[0]
print(f"{'ok  ' if ok else 'FAIL'} fast trajectory rms: true k {rms[0]:.4f} m, identified k {rms[1]:.4f} m "
      f"({100 * (rms[1] / rms[0] - 1):+.1f} %, limit +10 %)")
sys.exit(0 if ok else 1)
PY
if ((fail)); then echo "0 passed, 1 failed"; exit 1; fi
echo "1 passed, 0 failed"
