#!/usr/bin/env python3
"""Rotors lost in flight (issue 20): SCENARIO flies the stack with the rotor fault detector and plant
faults that take the thrust of rotors ROTORS (indices from 0, comma-separated) at LOSS_S (plant time, one
per rotor). Asserted on the recording (`mav report --json`, its tracking.dat; error = truth - reference)
and the flight's result:
  - the detector isolated those rotors and no other, each within MAX_DETECT_S of its loss (its log);
  - the allocator applied the failure sets (its status);
  - the largest tracking error after the loss is under MAX_ERROR_M, and its RMS from 2 s after the loss
    to the end of the phase the loss happened in is under MAX_RMS_M;
  - the flight completes: the scenario lands.
Prints the detection time, errors and the detector's nominal statistic before the loss.

check_rotor_loss.py MAV SCENARIO DOMAIN OUT_DIR ROTORS LOSS_S [MAX_DETECT_S [MAX_ERROR_M [MAX_RMS_M]]]"""
import json
import math
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import Checks, numbers, tracking_errors  # noqa: E402


def main():
    mav, scenario, domain, out_dir = sys.argv[1:5]
    rotors = [int(r) for r in sys.argv[5].split(",")]
    losses = [float(t) for t in sys.argv[6].split(",")]
    loss_s = min(losses)
    max_detect, max_error, max_rms = numbers(sys.argv[7:], [0.1, 0.2, 0.05])
    checks = Checks()
    check = checks.check
    os.makedirs(out_dir, exist_ok=True)
    rec = os.path.join(out_dir, "flight.mcap")
    fly = subprocess.run([mav, "fly", scenario, "--json", "--domain", domain, "--record", rec],
                         capture_output=True, text=True, timeout=600)
    with open(os.path.join(out_dir, "fly.log"), "w") as f:
        f.write(fly.stderr)
    completed = fly.returncode == 0 and json.loads(fly.stdout)["completed"]
    if not check(completed, "the flight completed (it landed)"):
        print(fly.stderr[-4000:])
    report_dir = os.path.join(out_dir, "report")
    rep = subprocess.run([mav, "report", rec, "--json", "--out", report_dir], capture_output=True, text=True,
                         timeout=300)
    if not check(rep.returncode == 0, "mav report"):
        print(rep.stderr[-4000:])
        return checks.finish()
    report = json.loads(rep.stdout)
    components = {c["component"]: c for c in report["components"]}
    detector = components.get("rotor_fault_detector")
    if not check(detector is not None, "the detector's status is recorded"):
        return checks.finish()
    n = detector["counters"]
    # One warning per isolated rotor: "rotor R: KIND (FRACTION) at T s; rotor_failures published".
    found = re.findall(r"\[rotor_fault_detector\] rotor (\d+): (motor stopped|thrust lost) \(([-0-9.]+)\) at ([0-9.]+) s",
                       fly.stderr)
    named = [int(r) - 1 for r, _, _, _ in found]
    check(n.get("detections") == len(rotors) and sorted(named) == sorted(rotors),
          f"isolated rotors {[r + 1 for r in named]} ({[r + 1 for r in rotors]}), {n.get('detections')} detection(s): "
          f"{[f'{k} {float(x):.2f}' for _, k, x, _ in found]}")
    for rotor, at in zip(rotors, losses):
        stamps = [float(t) for r, _, _, t in found if int(r) - 1 == rotor]
        if stamps:
            latency = stamps[0] - at
            check(0.0 <= latency < max_detect,
                  f"rotor {rotor + 1} isolated {latency * 1e3:.1f} ms after its loss (< {max_detect * 1e3:.0f})")
    allocator = components.get("allocator", {}).get("counters", {})
    check(allocator.get("failure_sets", 0) == len(rotors),
          f"the allocator applied {allocator.get('failure_sets')} failure set(s) ({len(rotors)})")
    print(f"detector's largest statistics before a declaration (the fault's own rise included): loss fraction {n.get('nominal_max_loss_permille', 0) / 1000:.3f}, "
          f"speed deficit {n.get('nominal_max_deficit_permille', 0) / 1000:.3f}")

    errors = tracking_errors(report_dir)
    after = [e for t, e in errors if t >= loss_s]
    worst = max(after) if after else float("inf")
    check(worst < max_error, f"largest tracking error after the loss {worst:.4f} m (< {max_error})")
    phase = next((p for p in report["phases"] if p["start_s"] <= loss_s < p["end_s"]), None)
    end = phase["end_s"] if phase else loss_s + 2.0
    settled = [e for t, e in errors if loss_s + 2.0 <= t < end]
    rms = math.sqrt(sum(e * e for e in settled) / len(settled)) if settled else float("inf")
    check(rms < max_rms, f"tracking RMS from 2 s after the loss to the end of its phase {rms:.4f} m (< {max_rms}), "
          f"{len(settled)} samples")
    return checks.finish()


if __name__ == "__main__":
    sys.exit(main())
