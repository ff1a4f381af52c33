#!/usr/bin/env python3
"""Runs `mav fly SCENARIO --json` and checks each phase's tracking error against bounds.

check_fly.py MAV SCENARIO DOMAIN [--deploy FILE] PHASE=MAX_RMS_M[:MAX_MAX_M[:MAX_Z_M]] ...
(MAX_Z_M bounds the largest z error of the phase: "z constant despite large attitude changes".)
Every listed phase must be present with samples covering its duration, and below its bounds."""
import json
import subprocess
import sys


def main():
    mav, scenario, domain = sys.argv[1:4]
    rest = sys.argv[4:]
    extra = []
    if rest and rest[0] == "--deploy":
        extra = ["--deploy", rest[1]]
        rest = rest[2:]
    bounds = {}
    for spec in rest:
        name, values = spec.split("=")
        parts = [float(v) for v in values.split(":")]
        bounds[name] = (parts[0], parts[1] if len(parts) > 1 else float("inf"),
                        parts[2] if len(parts) > 2 else float("inf"))
    run = subprocess.run([mav, "fly", scenario, "--json", "--domain", domain] + extra, capture_output=True, text=True, timeout=600)
    if run.returncode != 0:
        print(run.stderr[-4000:])
        print(f"0 passed, 1 failed: mav fly exited with {run.returncode}")
        return 1
    result = json.loads(run.stdout)
    phases = {p["name"]: p for p in result["phases"]}
    failed = 0
    for name, (max_rms, max_max, max_z) in bounds.items():
        p = phases.get(name)
        if p is None or p["samples"] < 100 or p["duration_s"] <= 0:
            print(f"FAIL {name}: missing or empty ({p})")
            failed += 1
            continue
        ok = p["rms_m"] < max_rms and p["max_m"] < max_max and p["max_axis_m"][2] < max_z
        print(f"{'ok  ' if ok else 'FAIL'} {name}: rms {p['rms_m']:.4f} m (< {max_rms}), max {p['max_m']:.4f} m (< {max_max}), "
              f"max z {p['max_axis_m'][2]:.4f} m (< {max_z}), "
              f"axes {[round(v, 4) for v in p['rms_axis_m']]}, {p['duration_s']:.2f} s")
        failed += 0 if ok else 1
    print(f"{len(bounds) - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
