#!/usr/bin/env python3
"""Checks `mav report --json` against the `mav fly --json` of the same flight.

check_report.py FLY.json REPORT_STDOUT.json OUT_DIR
Every plot is a non-empty PNG that index.html shows; report.json is what --json printed; per phase the
report's rms_m equals mav fly's: to 1e-6 relative when both saw the same number of samples (then they are
the same samples: mav fly's truth against the trajectory, the report's truth against the controller's
reference at the same stamp), within 2 % when both saw at least 98 % of them. Lockstep delivery is lossy
(mav fly's best-effort ground truth reader and the recorder both drop bursts, README: open issues), and a
few lost samples of a burst can move the RMS by more than 2 %: a phase with more losses is not compared.
Exit 0; 1 on a failed check; 2 if no phase could be compared (the caller flies again)."""
import json
import os
import sys

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
EXPECTED_PLOTS = ["top_view.png", "position.png", "velocity.png", "tracking_error.png", "rotor_speeds.png",
                  "estimator_error.png"]


def main():
    fly_path, stdout_path, out_dir = sys.argv[1:4]
    with open(fly_path) as f:
        fly = json.load(f)
    with open(stdout_path) as f:
        printed = json.load(f)
    with open(os.path.join(out_dir, "report.json")) as f:
        report = json.load(f)
    with open(os.path.join(out_dir, "index.html")) as f:
        html = f.read()
    failures = []
    checks = 0

    def check(ok, message):
        nonlocal checks
        checks += 1
        print(("ok   " if ok else "FAIL ") + message)
        if not ok:
            failures.append(message)

    check(printed == report, "report.json is the object --json printed")
    check(report["plots"] == EXPECTED_PLOTS, f"plots {report['plots']}")
    for plot in report["plots"]:
        path = os.path.join(out_dir, plot)
        with open(path, "rb") as f:
            head = f.read(8)
        check(os.path.getsize(path) > len(PNG_MAGIC) and head == PNG_MAGIC, f"{plot} is a non-empty PNG")
        check(f'<img src="{plot}"' in html, f"index.html shows {plot}")

    report_phases = {p["name"]: p for p in report["phases"]}
    compared = 0
    for f in fly["phases"]:
        r = report_phases.get(f["name"])
        if r is None:
            check(any("flight_phase" in w for w in report["warnings"]), f"{f['name']}: not in the recording, warned")
            continue
        expected = r["expected_samples"]
        same_samples = r["samples"] == f["samples"]
        if not same_samples and min(r["samples"], f["samples"]) < 0.98 * expected:
            print(f"skip {f['name']}: report {r['samples']}, mav fly {f['samples']} of {expected} samples "
                  f"(rms {r['rms_m']:.9f} and {f['rms_m']:.9f} m)")
            continue
        compared += 1
        tolerance = 1e-6 if same_samples else 0.02
        rel = abs(r["rms_m"] - f["rms_m"]) / f["rms_m"]
        check(rel <= tolerance, f"{f['name']}: rms report {r['rms_m']:.9f} m ({r['samples']} of {expected} samples), "
              f"mav fly {f['rms_m']:.9f} m ({f['samples']}): relative difference {rel:.2e} <= {tolerance:g}")
        if same_samples:
            check(abs(r["max_m"] - f["max_m"]) <= 1e-6 * f["max_m"] and abs(r["duration_s"] - f["duration_s"]) < 1e-9,
                  f"{f['name']}: max {r['max_m']} m = {f['max_m']} m, duration {r['duration_s']} s = {f['duration_s']} s")

    est = report["estimator"]
    check(est["samples"] > 1000 and 0 <= est["within_3sigma_all"] <= min(est["within_3sigma"]) <= 1,
          f"estimator: {est['samples']} samples, within 3 sigma {est['within_3sigma']}, all {est['within_3sigma_all']}")
    # On the 1 kHz topics of a lockstep flight stamp and seq advance together (1 ms per number): the counts
    # and the rate follow from the numbers seen and lost.
    topics = {(t["topic"], t["writer"]): t for t in report["topics"]}
    for name in ["imu", "ground_truth", "vehicle_state", "controller_reference", "rotor_command"]:
        t = topics.get(("mavstack/" + name, ""))
        if t is None:
            check(False, f"{name}: not in the report")
            continue
        span = t["last_seq"] - t["first_seq"]
        check(t["numbered"] and t["count"] - t["duplicates"] == span + 1 - t["lost_in_gaps"]
              and abs(t["rate_ratio"] - (t["count"] - 1) / span) < 1e-3,
              f"{name}: {t['count']} messages, seq {t['first_seq']}..{t['last_seq']}, {t['lost_in_gaps']} lost in "
              f"{t['seq_gaps']} gaps, {t['missing_before_first']} before the first, rate {t['rate_hz']:.2f} Hz")
    for hop in report["latency_us"]:
        check(hop["count"] > 1000 and hop["p50"] <= hop["p99"] <= hop["max"] and (hop["hop"] != "end_to_end" or hop["p50"] > 0),
              f"latency {hop['hop']}: {hop['count']} samples, p50 {hop['p50']} us, p99 {hop['p99']} us")
    check(len(report["rotors"]) >= 4 and all(r["max_rad_s"] > 100 for r in report["rotors"]),
          f"rotor speeds {[(r['min_rad_s'], r['max_rad_s']) for r in report['rotors']]}")
    print(f"{checks - len(failures)} passed, {len(failures)} failed, {compared} phases compared with mav fly")
    return 1 if failures else 0 if compared else 2


if __name__ == "__main__":
    sys.exit(main())
