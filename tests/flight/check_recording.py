#!/usr/bin/env python3
"""Integration test through a recording: flies a scenario with `mav fly --record`, computes the flight
report from the recording alone (`mav report --json`) and asserts on it:
  - per phase, the tracking error of ground truth against the controller's recorded reference
    (PHASE=MAX_RMS[:MAX_MAX[:MAX_Z]] in metres, as check_fly.py), with every sample of the phase there;
  - every topic the stack publishes periodically is present at its nominal rate (simulated time), from
    each writer's first sample on (`mav fly --record` starts the stack's components only once every writer
    has matched the recorder), and nearly complete (lost in gaps <= 0.1 %: best effort, taken over UDP while
    lockstep runs at ~10x real time; none has been seen lost since that gate, docs/BENCHMARKS.md, Recorder);
  - no sequence gaps on the reliable topics (requests, replies, trajectories, phases, status), and none
    of their samples missing before the first recorded one;
  - the estimator's error inside its 3-sigma bound on each axis at least 99 % of the time;
  - every component's last status counts no rejected or dropped input (issue 21: a nominal flight,
    lockstep re-sends included, rejects nothing), and every component that checks its inputs has one.

check_recording.py MAV SCENARIO DOMAIN OUT_DIR [--deploy FILE] PHASE=BOUNDS ..."""
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import Checks, flight_options  # noqa: E402

RELIABLE = {"mavstack/trajectory", "mavstack/trajectory_request", "mavstack/trajectory_reply",
            "mavstack/flight_phase", "mavstack/status"}
PERIODIC = {"mavstack/imu": 1000, "mavstack/rotor_speeds": 1000, "mavstack/ground_truth": 1000,
            "mavstack/vehicle_state": 1000, "mavstack/controller_reference": 1000,
            "mavstack/rate_thrust_command": 1000, "mavstack/angular_accel_thrust": 1000,
            "mavstack/rotor_command": 1000, "mavstack/pose": 20, "mavstack/vehicle_state/decimated": 50}


def main():
    mav, scenario, domain, out_dir = sys.argv[1:5]
    rest = sys.argv[5:]
    extra, bounds = flight_options(rest)
    os.makedirs(out_dir, exist_ok=True)
    rec = os.path.join(out_dir, "flight.mcap")
    fly = subprocess.run([mav, "fly", scenario, "--json", "--domain", domain, "--record", rec] + extra,
                         capture_output=True, text=True, timeout=900)
    if fly.returncode != 0:
        print(fly.stderr[-4000:])
        print(f"0 passed, 1 failed: mav fly exited with {fly.returncode}")
        return 1
    rep = subprocess.run([mav, "report", rec, "--json", "--out", os.path.join(out_dir, "report")],
                         capture_output=True, text=True, timeout=300)
    if rep.returncode != 0:
        print(rep.stderr[-4000:])
        print(f"0 passed, 1 failed: mav report exited with {rep.returncode}")
        return 1
    report = json.loads(rep.stdout)
    checks = Checks()
    check = checks.check

    checks.phase_bounds(report, bounds)
    topics = {}
    for t in report["topics"]:
        topics.setdefault(t["topic"], []).append(t)
    for topic, nominal in PERIODIC.items():
        rows = topics.get(topic, [])
        if len(rows) != 1:
            check(False, f"{topic}: {len(rows)} rows in the report (expected 1)")
            continue
        t = rows[0]
        check(abs(t["rate_hz"] / nominal - 1) < 0.005 and t["missing_before_first"] == 0
              and t["lost_in_gaps"] <= 0.001 * t["count"],
              f"{topic}: {t['rate_hz']:.2f} Hz in simulated time (nominal {nominal}), {t['count']} samples, "
              f"{t['missing_before_first']} missing before the first, {t['lost_in_gaps']} lost in gaps")
    for topic in sorted(RELIABLE):
        rows = topics.get(topic, [])
        gaps = sum(t["seq_gaps"] for t in rows)
        before = sum(t["missing_before_first"] for t in rows)
        check(bool(rows) and gaps == 0 and before == 0,
              f"{topic}: {sum(t['count'] for t in rows)} samples, {gaps} sequence gaps, {before} missing before the first")
    est = report["estimator"]
    check(est["samples"] > 1000 and min(est["within_3sigma"]) >= 0.99,
          f"estimator error inside 3 sigma: {[round(v, 4) for v in est['within_3sigma']]} of {est['samples']} (>= 0.99)")
    components = {c["component"]: c for c in report["components"]}
    for name in ("plant", "estimator", "position_controller", "rate_controller", "allocator", "trajectory_service"):
        c = components.get(name)
        checked = c is not None and any(k.endswith("_future") for k in c["counters"])
        check(checked and not c["rejections"],
              f"{name}: input checks in its status {checked}, rejected or dropped: {c['rejections'] if c else '-'}")
    return checks.finish()


if __name__ == "__main__":
    sys.exit(main())
