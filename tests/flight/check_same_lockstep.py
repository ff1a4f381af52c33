#!/usr/bin/env python3
"""Flies one lockstep scenario in two deployments (e.g. composed in one process and one process per
component) with recordings, and checks that they are the same flight: the same phase windows, and ground
truth, the estimate and the controller's reference bit-identical at every common stamp, and the per-phase
RMS (mav report on each recording) equal.

Why identical: lockstep makes every step wait for its answer, and the stack answers each step from the
inputs of that step whatever their arrival order (estimator: a pose goes in after the state of its IMU
sample, and its IMU and pose readers get the plant's samples in write order; rate loop: IMU, command and
state of the step). The plant starts its clock once the stack's readers, not the recorder's in their
place, have matched. A lost sample is asked for again (the plant re-sends the step) and every component
answers a re-sent step with the same answer as before (components/runtime/include/mavstack/runtime/lockstep.hpp).

Three things would make the flights part, each a reaction to the wall clock; a run with one is told apart
(plant's log, recording) and the check then falls back to closeness, unless --strict:
  - a lockstep timeout: a step unanswered for give_up_s (a component of the loop gone), the plant steps on;
  - a rate-loop fallback: on a final call with an input's writer gone, or on a last call;
  - a trajectory taken up late: it reached the controller after its start (the runner's view of simulated
    time lags, so it can send a request later than it thinks).
Closeness: ground truth within 0.5 mm, the estimate within 1 cm (0.5 mm at 99 % of the stamps from the
first phase on), the reference within 1e-6 m, and each phase's RMS within 2 %.

check_same_lockstep.py MAV SCENARIO DOMAIN OUT_DIR DEPLOY_A DEPLOY_B [--busy N] [--strict]
  --busy N  fly B while N busy-loop processes keep the CPUs loaded (A flies on the idle machine)
  --strict  the flights must be identical: any departure above fails"""
import bisect
import json
import os
import re
import struct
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


# After a lockstep timeout only: topic: (tolerance in m that every common stamp meets, compared from the
# first phase's start only, tolerance that 99 % of them meet)
TOLERANCE = {"mavstack/ground_truth": (5e-4, False, 5e-4), "mavstack/vehicle_state": (1e-2, True, 5e-4),
             "mavstack/controller_reference": (1e-6, False, 1e-6)}
IDENTICAL = {topic: (0.0, False, 0.0) for topic in TOLERANCE}


def departures(path):
    """What in this recording is known to make a lockstep flight part from another: rate-loop fallback
    answers, trajectories taken up after their start."""
    starts, first_flown, reference_stamps, fallbacks = {}, {}, [], 0
    for topic, _, _, data in mcap_messages.messages(path):
        if topic == "mavstack/trajectory":  # header, trajectory_id, request_id, start_time_ns
            trajectory_id, _, start = struct.unpack_from("<QQQ", data, 4 + 24)
            starts[trajectory_id] = start
        elif topic == "mavstack/controller_reference":  # header, trajectory_id (0: hover)
            stamp, trajectory_id = mcap_messages.header(data)[0], struct.unpack_from("<Q", data, 4 + 24)[0]
            reference_stamps.append(stamp)
            if trajectory_id and stamp < first_flown.get(trajectory_id, float("inf")):
                first_flown[trajectory_id] = stamp
        elif topic == "mavstack/angular_accel_thrust":  # header, w_dot[3], thrust, status_flags
            fallbacks += struct.unpack_from("<I", data, 4 + 56)[0] & 1  # CONTROL_FALLBACK
    out = [f"{fallbacks} rate-loop fallback answers"] if fallbacks else []
    reference_stamps.sort()
    for trajectory_id, start in sorted(starts.items()):
        i = bisect.bisect_left(reference_stamps, start)  # the first reference that should fly it
        if trajectory_id in first_flown and i < len(reference_stamps) and first_flown[trajectory_id] > reference_stamps[i]:
            out.append(f"trajectory {trajectory_id} taken up at {first_flown[trajectory_id] * 1e-9:.3f} s, "
                       f"after its start {start * 1e-9:.3f} s")
    return out


def lockstep_timeouts(stderr):
    """The plant's own count, from the line it logs when it stops (None if it logged none)."""
    found = re.findall(r"\[plant\] stopped at .* (\d+) lockstep timeouts", stderr)
    return int(found[-1]) if found else None


def busy_loops(count):
    """`count` processes that spin at normal priority until killed (each is killed after the flight)."""
    return [subprocess.Popen([sys.executable, "-c", "import time\nend = time.time() + 900\nwhile time.time() < end: pass"])
            for _ in range(count)]


def main():
    args = sys.argv[1:]
    strict = "--strict" in args
    if strict:
        args.remove("--strict")
    busy = 0
    if "--busy" in args:
        i = args.index("--busy")
        busy = int(args[i + 1])
        del args[i:i + 2]
    mav, scenario, domain, out_dir, deploy_a, deploy_b = args[0:6]
    os.makedirs(out_dir, exist_ok=True)
    recs, results, phases, timeouts, parted = [], [], [], [], []
    for i, deploy in enumerate((deploy_a, deploy_b)):
        rec = os.path.join(out_dir, f"same_lockstep_{domain}_{i}.mcap")
        loops = busy_loops(busy) if i == 1 else []
        try:
            run = subprocess.run([mav, "fly", scenario, "--deploy", deploy, "--domain", str(int(domain) + i), "--record",
                                  rec, "--json"], capture_output=True, text=True, timeout=600)
        finally:
            for p in loops:
                p.kill()
                p.wait()
        if loops:
            print(f"{os.path.basename(deploy)} flown with {busy} busy processes")
        if run.returncode != 0:
            print(run.stderr[-4000:])
            print(f"FAIL: mav fly with {deploy} exited with {run.returncode}")
            return 1
        if "not deterministic" in run.stderr:
            print("FAIL: the runner reports a late phase start:\n" + run.stderr[-2000:])
            return 1
        timeouts.append(lockstep_timeouts(run.stderr))
        if timeouts[-1] is None:
            print(run.stderr[-2000:])
            print(f"FAIL: the plant of {deploy} did not log its lockstep timeouts")
            return 1
        parted += [f"{os.path.basename(deploy)}: {d}" for d in departures(rec)]
        if timeouts[-1]:
            parted.append(f"{os.path.basename(deploy)}: {timeouts[-1]} lockstep timeouts")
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
        print(f"{os.path.basename(deploy)}: {timeouts[-1]} lockstep timeouts, " +
              ", ".join(f"{p['name']} rms {p['rms_m']:.6f} m" for p in results[-1]["phases"]))
    identical = not parted
    print("no timeout, fallback or late trajectory: the flights must be identical" if identical else
          "the flights need only be close: " + "; ".join(parted))
    if strict and not identical:
        print("FAIL: --strict: the flights must be identical, but " + "; ".join(parted))
        return 1
    failed = 0
    ok = phases[0] == phases[1] and len(phases[0]) == len(results[0]["phases"])
    print(f"{'ok  ' if ok else 'FAIL'} phase windows: {phases[0]} / {phases[1]}")
    failed += not ok
    first_start = phases[0][0][2] if phases[0] else 0
    for topic, (tolerance, from_first_phase, tolerance_99) in (IDENTICAL if identical else TOLERANCE).items():
        a, b = recs[0][topic], recs[1][topic]
        common = [t for t in sorted(set(a) & set(b)) if not from_first_phase or t >= first_start]
        diffs = sorted(max(abs(x - y) for x, y in zip(a[t], b[t])) for t in common)
        worst = diffs[-1] if diffs else float("inf")
        p99 = diffs[int(0.99 * (len(diffs) - 1))] if diffs else float("inf")
        ok = (len(set(a) & set(b)) >= 0.95 * max(len(a), len(b)) and len(common) > 5000 and worst <= tolerance
              and p99 <= tolerance_99)
        print(f"{'ok  ' if ok else 'FAIL'} {topic}: {len(common)} common stamps of {len(a)} / {len(b)}"
              f"{' from the first phase' if from_first_phase else ''}, largest difference {worst:.3g} m (<= {tolerance}), "
              f"99 % within {p99:.3g} m (<= {tolerance_99}), {sum(d == 0 for d in diffs)} identical")
        if not ok:  # where the flights part: the clue to a cause this check does not know yet
            parting = next((t for t in common if a[t] != b[t]), None)
            print(f"     first stamp that differs: {parting * 1e-9 if parting is not None else None} s")
        failed += not ok
    for pa, pb in zip(results[0]["phases"], results[1]["phases"]):
        ok = abs(pa["rms_m"] - pb["rms_m"]) <= (0.0 if identical else 0.02) * max(pa["rms_m"], pb["rms_m"])
        print(f"{'ok  ' if ok else 'FAIL'} {pa['name']}: rms {pa['rms_m']:.6f} / {pb['rms_m']:.6f} m "
              f"({'equal' if identical else 'within 2 %'})")
        failed += not ok
    checks = 1 + len(TOLERANCE) + len(results[0]["phases"])
    print(f"{checks - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
