#!/usr/bin/env python3
"""Sensor faults flown through (issue 20): FAULTY is tests/flight/sensor_clean.yaml with one fault, same seed,
composed lockstep; CLEAN_DIR holds the clean flight's `mav report` (the ctest fixture flies it with
`--clean`). Asserted on the recordings (report JSON and tracking.dat, error = truth - reference), in every flight
that the rotor fault detector declares nothing, and:
  dropout   2 s without poses: the estimator publishes STATE_DEGRADED once, for the dropout less its pose
            timeout; its error at the end of the dropout is under 0.5 m, the estimate jumps by less than
            5 cm when poses return, and the tracking error stays under 0.5 m;
  spike     one IMU sample glitched: counted by the estimator and the rate loop, and the tracking error
            differs from the clean flight's by less than 2 cm at every stamp;
  outliers  1 % of the poses off by 0.3-1 m: gated (the estimator counts outliers), tracking RMS of every
            phase within 20 % of the clean flight's;
  late      every pose 80 ms late (stamped when valid): fused as delayed measurements, tracking RMS of
            every phase within 20 % of the clean flight's.

check_sensor_faults.py MAV --clean SCENARIO DOMAIN OUT_DIR
check_sensor_faults.py MAV KIND SCENARIO DOMAIN OUT_DIR CLEAN_DIR"""
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import Checks, tracking_errors  # noqa: E402


def fly(mav, scenario, domain, out_dir, check):
    """Flies and reports; returns (report, {stamp: error norm}) or None."""
    os.makedirs(out_dir, exist_ok=True)
    rec = os.path.join(out_dir, "flight.mcap")
    f = subprocess.run([mav, "fly", scenario, "--json", "--domain", domain, "--record", rec],
                       capture_output=True, text=True, timeout=600)
    if not check(f.returncode == 0 and json.loads(f.stdout)["completed"], f"mav fly {scenario} completed"):
        print(f.stderr[-4000:])
        return None
    report_dir = os.path.join(out_dir, "report")
    r = subprocess.run([mav, "report", rec, "--json", "--out", report_dir], capture_output=True, text=True,
                       timeout=300)
    if not check(r.returncode == 0, "mav report"):
        print(r.stderr[-4000:])
        return None
    report = json.loads(r.stdout)
    # The composed stack's rotor fault detector: no rotor has failed, none may be declared.
    detections = counter(report, "rotor_fault_detector", "detections")
    check(detections == 0, f"no false rotor failure: rotor_fault_detector detections {detections} (0)")
    return report, tracking(report_dir)


def tracking(report_dir):
    return {round(t, 3): e for t, e in tracking_errors(report_dir)}


def counter(report, component, name):
    for c in report["components"]:
        if c["component"] == component:
            return c["counters"].get(name, 0)
    return None


def main():
    mav, kind = sys.argv[1:3]
    checks = Checks()
    check = checks.check
    if kind == "--clean":
        scenario, domain, out_dir = sys.argv[3:6]
        fly(mav, scenario, domain, out_dir, check)
        return checks.finish()
    scenario, domain, out_dir, clean_dir = sys.argv[3:7]
    with open(os.path.join(clean_dir, "report", "report.json")) as f:
        clean = json.load(f)
    clean_errors = tracking(os.path.join(clean_dir, "report"))
    flown = fly(mav, scenario, domain, out_dir, check)
    if flown is None:
        return checks.finish()
    report, errors = flown
    worst = max(errors.values())
    if kind == "dropout":
        d = report["estimator"]["degraded"]
        check(len(d) == 1 and 1.0 < d[0]["to_s"] - d[0]["from_s"] <= 2.0,
              f"STATE_DEGRADED published once, for {[round(x['to_s'] - x['from_s'], 3) for x in d]} s of a 2 s dropout")
        if d:
            check(d[0]["error_at_end_m"] < 0.5, f"estimate error at the end of the dropout {d[0]['error_at_end_m']:.4f} m (< 0.5)")
            check(d[0]["jump_after_m"] < 0.05, f"estimate jump when poses return {d[0]['jump_after_m']:.4f} m (< 0.05)")
        check(worst < 0.5, f"largest tracking error {worst:.4f} m (< 0.5)")
    elif kind == "spike":
        common = [t for t in errors if t in clean_errors]
        diff = max(abs(errors[t] - clean_errors[t]) for t in common)
        check(len(common) > 1000 and diff < 0.02,
              f"tracking error differs from the clean flight's by at most {diff:.5f} m (< 0.02) over {len(common)} stamps")
        for c in ("estimator", "rate_controller"):
            n = counter(report, c, "imu_spike_rejected")
            check(n is not None and n >= 1, f"{c}: imu_spike_rejected {n} (>= 1)")
    elif kind in ("outliers", "late"):
        clean_rms = {p["name"]: p["rms_m"] for p in clean["phases"]}
        for p in report["phases"]:
            ref = clean_rms.get(p["name"])
            check(ref is not None and p["rms_m"] <= 1.2 * ref,
                  f"{p['name']}: rms {p['rms_m']:.4f} m, clean {ref} m (<= +20 %)")
        name = "poses_outliers" if kind == "outliers" else "poses_delayed"
        n = counter(report, "estimator", name)
        check(n is not None and n >= 1, f"estimator: {name} {n} (>= 1)")
    else:
        check(False, f"unknown kind {kind}")
    return checks.finish()


if __name__ == "__main__":
    sys.exit(main())
