#!/usr/bin/env python3
"""A flight component killed -9 twice in a real-time flight (issue 20): while `mav fly --record` flies
SCENARIO (tests/flight/realtime_kill.yaml), COMPONENT's process is killed once in the middle of the hover
and once in the middle of the diagonal; `mav launch` respawns it each time. Asserted on the recording
(`mav report --json` and its tracking.dat) and mav fly's result:
  - the flight completes (every phase), and mav launch restarted the process exactly twice;
  - the component's output stops and comes back twice: two writer restarts of its topic, and every
    outage of it shorter than MAX_RESPAWN_S (the time to respawn, printed); for the trajectory service, which
    publishes only on request, its status does (two new status writers);
  - the vehicle stays within MAX_ERROR_M of its reference during the whole flight, and is tracking again
    (error under TRACKING_M) from 2 s after each outage;
  - no component counts a non-finite sample (nothing NaN was flown).

check_kill.py MAV SCENARIO DOMAIN OUT_DIR COMPONENT [MAX_ERROR_M [TRACKING_M [MAX_RESPAWN_S]]]"""
import json
import os
import signal
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import Checks, numbers, tracking_errors  # noqa: E402

# What each component publishes periodically, whose silence is the component's absence.
OUTPUT = {"estimator": "mavstack/vehicle_state", "position_controller": "mavstack/rate_thrust_command",
          "rate_controller": "mavstack/angular_accel_thrust", "allocator": "mavstack/rotor_command",
          "trajectory_service": None}
# When to kill, after the service logged a trajectory as planned: mid-hover (takeoff 2.5 s + settle 1 s,
# then 4 s of hover) and mid-diagonal (5.07 s).
KILLS = [("trajectory 1 planned", 5.5), ("trajectory 2 planned", 2.5)]


def process_of(component):
    """The pid of the `mav run` whose process file is stack/COMPONENT.yaml, or None."""
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/cmdline") as f:
                argv = f.read().split("\0")
        except OSError:
            continue
        if "run" in argv and any(a.endswith(f"/stack/{component}.yaml") for a in argv):
            return int(pid)
    return None


def main():
    mav, scenario, domain, out_dir, component = sys.argv[1:6]
    max_error, tracking, max_respawn = numbers(sys.argv[6:], [0.30, 0.10, 2.0])
    checks = Checks()
    check = checks.check
    os.makedirs(out_dir, exist_ok=True)
    rec = os.path.join(out_dir, "flight.mcap")
    fly = subprocess.Popen([mav, "fly", scenario, "--json", "--domain", domain, "--record", rec],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    log, seen = [], threading.Event()

    def read_log():
        for line in fly.stderr:
            log.append(line)
            seen.set()
    reader = threading.Thread(target=read_log, daemon=True)
    reader.start()
    killed = 0
    deadline = time.monotonic() + 120
    for key, after_s in KILLS:
        while fly.poll() is None and time.monotonic() < deadline and not any(key in line for line in log):
            seen.wait(0.05)
            seen.clear()
        time.sleep(after_s)
        victim = process_of(component)
        if victim is None or fly.poll() is not None:
            break
        os.kill(victim, signal.SIGKILL)
        killed += 1
        print(f"killed {component} (pid {victim}) {after_s} s after '{key}'")
    # stdout here, stderr by the reader alone (communicate() would read it too and take lines from it).
    out = fly.stdout.read()
    try:
        fly.wait(timeout=300)
    except subprocess.TimeoutExpired:
        fly.kill()
        fly.wait()
    reader.join(timeout=30)
    text = "".join(log)
    with open(os.path.join(out_dir, "fly.log"), "w") as f:
        f.write(text)
    check(killed == len(KILLS), f"{component} killed {killed} times ({len(KILLS)})")
    launch = [line.strip() for line in log if f"process '{component}'" in line and "[launch]" in line]
    restarts = sum("was killed by signal 9; restart" in line for line in launch)
    check(restarts == killed, f"mav launch restarted it {restarts} times ({killed}): {launch}")
    if fly.returncode != 0:
        print(text[-4000:])
        check(False, f"mav fly exited with {fly.returncode}")
        return checks.finish()
    result = json.loads(out)
    check(result["completed"], f"the flight completed: {[p['name'] for p in result['phases']]}")
    report_dir = os.path.join(out_dir, "report")
    rep = subprocess.run([mav, "report", rec, "--json", "--out", report_dir], capture_output=True, text=True,
                         timeout=300)
    if rep.returncode != 0:
        print(rep.stderr[-4000:])
        check(False, f"mav report exited with {rep.returncode}")
        return checks.finish()
    report = json.loads(rep.stdout)

    topic = OUTPUT[component]
    ends = []
    if topic:
        rows = [t for t in report["topics"] if t["topic"] == topic]
        outages = [o for t in rows for o in t["outages"]]
        gone = [round(b - a, 3) for a, b in outages]
        lives = sum(t["writer_restarts"] for t in rows)
        # A respawned writer may stutter once more while its inputs are rediscovered (seen: 0.33 s): every
        # silence counts against the bound, the kills are the writer restarts.
        check(len(outages) >= killed and lives == killed and all(g < max_respawn for g in gone),
              f"{topic}: {len(outages)} outages (>= {killed}), {lives} writer restarts ({killed}); silent for "
              f"{gone} s (< {max_respawn})")
        # One episode per kill: outages less than 2 s apart are one respawn (its stutter included).
        episodes = []
        for a, b in sorted(outages):
            if episodes and a - episodes[-1][1] < 2.0:
                episodes[-1][1] = b
            else:
                episodes.append([a, b])
        check(len(episodes) == killed, f"{len(episodes)} respawn episodes ({killed}): {episodes}")
        ends = [b for _, b in episodes]
    else:
        writers = [t for t in report["topics"] if t["topic"] == "mavstack/status" and t["writer"] == component]
        writers.sort(key=lambda t: t["first_stamp_s"])
        gone = [round(b["first_stamp_s"] - a["last_stamp_s"], 3) for a, b in zip(writers, writers[1:])]
        # Status every 0.5 s: a respawn shows up to one period late.
        check(len(writers) == killed + 1 and all(g < max_respawn + 0.5 for g in gone),
              f"status of {component}: {len(writers)} writers ({killed + 1}); silent for {gone} s "
              f"(< {max_respawn + 0.5}, status every 0.5 s)")

    errors = tracking_errors(report_dir)
    worst = max(e for _, e in errors)
    check(len(errors) > 1000 and worst < max_error,
          f"largest tracking error {worst:.4f} m (< {max_error}) over {len(errors)} samples")
    # Each respawn's window: from 2 s after it to the next outage (the next kill), or the end of the flight.
    starts = [a for a, _ in episodes] if topic else []
    for end in ends:
        until = min([a for a in starts if a > end] + [float("inf")])
        after = [e for t, e in errors if end + 2.0 <= t < until]
        late = max(after) if after else float("inf")
        check(late < tracking, f"tracking again 2 s after the respawn at {end:.3f} s: error up to {late:.4f} m "
              f"(< {tracking})")
    non_finite = [f"{c['component']}.{k} {v}" for c in report["components"] for k, v in c["rejections"].items()
                  if k.endswith("_non_finite")]
    check(not non_finite, f"no non-finite samples: {', '.join(non_finite) or 'none'}")
    return checks.finish()


if __name__ == "__main__":
    sys.exit(main())
