#!/usr/bin/env python3
"""Hostile samples in a running lockstep flight (issue 21): while `mav fly --record` flies SCENARIO,
tests/flight/sample_injector.cpp writes, mid-flight, one duplicate IMU sample and one stamped an hour ahead
into the stack's imu topic. Asserted on the recording alone (`mav report --json`):
  - the injector did inject, inside the flight;
  - the flight holds its bounds per phase (PHASE=MAX_RMS[:MAX_MAX[:MAX_Z]] in metres, as check_fly.py) and
    the estimator's error stays inside its 3-sigma bound 99 % of the time (before, the far-future sample
    blinded the estimator for good);
  - the estimator and the rate loop (and the rotor fault detector, where the deployment has one) each count
    exactly one far-future IMU sample and one duplicate (or, if the plant had moved on by then, reordered)
    IMU sample, and no component counts any other rejection.

check_injected.py MAV INJECTOR SCENARIO DOMAIN OUT_DIR [--deploy FILE] PHASE=BOUNDS ..."""
import json
import os
import signal
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import Checks, flight_options  # noqa: E402

IMU_READERS = ("estimator", "rate_controller", "rotor_fault_detector")
OPTIONAL = ("rotor_fault_detector",)  # in the composed stack only


def main():
    mav, injector, scenario, domain, out_dir = sys.argv[1:6]
    rest = sys.argv[6:]
    extra, bounds = flight_options(rest)
    os.makedirs(out_dir, exist_ok=True)
    rec = os.path.join(out_dir, "flight.mcap")
    peer = subprocess.Popen([injector, domain], stdout=subprocess.PIPE, text=True)
    ready = peer.stdout.readline()
    checks = Checks()
    check = checks.check
    if "ready" not in ready:
        peer.kill()
        check(False, f"sample_injector did not start: {ready!r}")
        return checks.finish()
    fly = subprocess.run([mav, "fly", scenario, "--json", "--domain", domain, "--record", rec] + extra,
                         capture_output=True, text=True, timeout=900)
    peer.send_signal(signal.SIGTERM)
    try:
        out, _ = peer.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        peer.kill()
        out, _ = peer.communicate()
        check(False, "sample_injector did not stop on SIGTERM within 30 s")
    check(peer.returncode == 0 and "injected at" in out,
          f"sample_injector exit {peer.returncode}: {out.strip() or 'no injection'}")
    if fly.returncode != 0:
        print(fly.stderr[-4000:])
        check(False, f"mav fly exited with {fly.returncode}")
        return checks.finish()
    rep = subprocess.run([mav, "report", rec, "--json", "--out", os.path.join(out_dir, "report")],
                         capture_output=True, text=True, timeout=300)
    if rep.returncode != 0:
        print(rep.stderr[-4000:])
        check(False, f"mav report exited with {rep.returncode}")
        return checks.finish()
    report = json.loads(rep.stdout)
    if "injected at" in out:
        stamp_s = int(out.split("injected at ")[1].split()[0]) * 1e-9
        end_s = max((p["end_s"] for p in report["phases"]), default=0.0)
        check(stamp_s < end_s, f"injected at {stamp_s:.3f} s, before the flight's end at {end_s:.3f} s")
    checks.phase_bounds(report, bounds)
    est = report["estimator"]
    check(est["samples"] > 1000 and min(est["within_3sigma"]) >= 0.99,
          f"estimator error inside 3 sigma: {[round(v, 4) for v in est['within_3sigma']]} of {est['samples']} (>= 0.99)")
    components = {c["component"]: c for c in report["components"]}
    for name in IMU_READERS:
        c = components.get(name)
        if c is None:
            if name not in OPTIONAL:
                check(False, f"{name}: no status in the recording")
            continue
        n = c["counters"]
        check(n.get("imu_future") == 1 and n.get("imu_duplicate", 0) + n.get("imu_reordered", 0) == 1,
              f"{name}: imu_future {n.get('imu_future')} (1), imu_duplicate {n.get('imu_duplicate')} + "
              f"imu_reordered {n.get('imu_reordered')} (1)")
    expected = {"imu_future", "imu_duplicate", "imu_reordered", "imu_rejected"}
    others = [f"{c['component']}.{k} {v}" for c in report["components"] for k, v in c["rejections"].items()
              if not (c["component"] in IMU_READERS and k in expected)]
    check(not others, f"no other rejections: {', '.join(others) or 'none'}")
    return checks.finish()


if __name__ == "__main__":
    sys.exit(main())
