#!/usr/bin/env python3
"""Flies one lockstep scenario in two deployments (e.g. composed in one process and one process per
component) with recordings, and checks that they are the same flight: the same phase windows, the
controller's reference equal at every common stamp, ground truth within 0.5 mm over the whole flight and
the estimate within 0.5 mm at 99 % of the stamps from the first phase on (before it the vehicle sits on
the ground while the filter converges; at most 1 cm anywhere), and per-phase RMS (mav report on each
recording) within 2 %.

Why not bit-identical: lockstep makes every step wait for its answer, and the stack answers each step
from the inputs of that step whatever their arrival order (estimator: poses by stamp; rate loop: IMU,
command and state of the step). What remains is the start: until discovery between all components has
completed, a first step can go unanswered in one deployment and the plant steps on with its fallback,
which leaves differences of ~1e-5 m that the loop then damps. And the pose and the IMU are two topics:
DDS does not order samples across writers, so a pose can reach the estimator after the IMU sample that
follows its stamp; it is then fused (at its stamp, re-propagated) one IMU sample later, and the estimates
of one run differ for 1-2 ms by up to a few mm before they agree again (seen: 10 of 15000 samples).

check_same_lockstep.py MAV SCENARIO DOMAIN OUT_DIR DEPLOY_A DEPLOY_B"""
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
import mcap_messages  # noqa: E402

# Byte offset of p_W after the encapsulation header (StampHeader first; ControllerReference then has trajectory_id).
P_OFFSET = {"mavstack/ground_truth": 24, "mavstack/vehicle_state": 24, "mavstack/controller_reference": 32}


def positions(path):
    out = {t: {} for t in P_OFFSET}
    phases = []
    for topic, _, _, data in mcap_messages.messages(path):
        if topic in P_OFFSET:
            out[topic][mcap_messages.header(data)[0]] = mcap_messages.doubles(data, P_OFFSET[topic], 3)
        elif topic == "mavstack/flight_phase":
            phases.append(mcap_messages.flight_phase(data))
    return out, sorted(phases)


# topic: (tolerance in m that every common stamp meets, compared from the first phase's start only,
#         tolerance that 99 % of them meet)
TOLERANCE = {"mavstack/ground_truth": (5e-4, False, 5e-4), "mavstack/vehicle_state": (1e-2, True, 5e-4),
             "mavstack/controller_reference": (1e-6, False, 1e-6)}


def main():
    mav, scenario, domain, out_dir, deploy_a, deploy_b = sys.argv[1:7]
    os.makedirs(out_dir, exist_ok=True)
    recs, results, phases = [], [], []
    for i, deploy in enumerate((deploy_a, deploy_b)):
        rec = os.path.join(out_dir, f"same_lockstep_{i}.mcap")
        run = subprocess.run([mav, "fly", scenario, "--deploy", deploy, "--domain", str(int(domain) + i), "--record", rec,
                              "--json"], capture_output=True, text=True, timeout=600)
        if run.returncode != 0:
            print(run.stderr[-4000:])
            print(f"FAIL: mav fly with {deploy} exited with {run.returncode}")
            return 1
        if "not deterministic" in run.stderr:
            print("FAIL: the runner reports a late phase start:\n" + run.stderr[-2000:])
            return 1
        rec_positions, rec_phases = positions(rec)
        recs.append(rec_positions)
        phases.append(rec_phases)
        # Per-phase RMS from the recording (complete), not mav fly's own best-effort ground-truth reader.
        rep = subprocess.run([mav, "report", rec, "--json", "--out", rec + "_report"], capture_output=True, text=True,
                             timeout=300)
        if rep.returncode != 0:
            print(rep.stderr[-2000:])
            print(f"FAIL: mav report on {rec} exited with {rep.returncode}")
            return 1
        results.append(json.loads(rep.stdout))
        print(f"{os.path.basename(deploy)}: " + ", ".join(f"{p['name']} rms {p['rms_m']:.6f} m" for p in results[-1]["phases"]))
    failed = 0
    ok = phases[0] == phases[1] and len(phases[0]) == len(results[0]["phases"])
    print(f"{'ok  ' if ok else 'FAIL'} phase windows: {phases[0]} / {phases[1]}")
    failed += not ok
    first_start = phases[0][0][2] if phases[0] else 0
    for topic, (tolerance, from_first_phase, tolerance_99) in TOLERANCE.items():
        a, b = recs[0][topic], recs[1][topic]
        common = [t for t in sorted(set(a) & set(b)) if not from_first_phase or t >= first_start]
        diffs = sorted(max(abs(x - y) for x, y in zip(a[t], b[t])) for t in common)
        worst = diffs[-1] if diffs else float("inf")
        p99 = diffs[int(0.99 * (len(diffs) - 1))] if diffs else float("inf")
        ok = (len(set(a) & set(b)) >= 0.95 * max(len(a), len(b)) and len(common) > 5000 and worst < tolerance
              and p99 < tolerance_99)
        print(f"{'ok  ' if ok else 'FAIL'} {topic}: {len(common)} common stamps of {len(a)} / {len(b)}"
              f"{' from the first phase' if from_first_phase else ''}, largest difference {worst:.3g} m (< {tolerance}), "
              f"99 % within {p99:.3g} m (< {tolerance_99}), {sum(d == 0 for d in diffs)} identical")
        failed += not ok
    for pa, pb in zip(results[0]["phases"], results[1]["phases"]):
        ok = abs(pa["rms_m"] - pb["rms_m"]) <= 0.02 * max(pa["rms_m"], pb["rms_m"])
        print(f"{'ok  ' if ok else 'FAIL'} {pa['name']}: rms {pa['rms_m']:.6f} / {pb['rms_m']:.6f} m (within 2 %)")
        failed += not ok
    checks = 1 + len(TOLERANCE) + len(results[0]["phases"])
    print(f"{checks - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
