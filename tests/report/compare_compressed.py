#!/usr/bin/env python3
"""Compression changes nothing a reader sees: flies one lockstep scenario (one seed) three times with
`mav fly --record` and --compression none, zstd and lz4, then
  - decodes every recording (tests/support/mcap_messages.py, decompressing with the zstd and lz4 tools:
    a reader independent of the recorder's) and compares the messages one by one, topic by topic, over
    the flown phases (stamps before the last phase's end: the tail after it depends on when the
    deployment stopped): same stamps, sequence numbers and bytes, derived Foxglove channels included;
    status (pids, wall-clock counters) and the IMU's lockstep re-sends (attempt > 0) are left out;
  - runs `mav report --json` on each and compares its per-phase table exactly, and its plot data
    (tracking.dat, estimator.dat, rotors.dat) row by row up to the shortest file's last second.

compare_compressed.py MAV SCENARIO DOMAIN OUT_DIR"""
import json
import os
import struct
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import mcap_messages  # noqa: E402
from checks import Checks  # noqa: E402

COMPRESSIONS = ["none", "zstd", "lz4"]
IMU_ATTEMPT_OFFSET = 72  # ImuSample body: header 24, gyro_B 24, accel_B 24, then lockstep_attempt (uint16)


def stamp_of(topic, data):
    """Stamp (ns) a message refers to: its header, or the Foxglove message's own timestamp."""
    if not topic.startswith("mavstack/scene/"):
        return mcap_messages.header(data)[0]
    if topic.endswith("_error"):  # mavstack::scene::ErrorVector: stamp_ns first
        return struct.unpack_from("<Q", data, 4)[0]
    if topic.startswith("mavstack/scene/tf/") or topic == "mavstack/scene/trajectory_poses":
        sec, nsec = struct.unpack_from("<II", data, 4)  # FrameTransform, PosesInFrame: timestamp first
    else:
        sec, nsec = struct.unpack_from("<II", data, 4 + 8)  # SceneUpdate: 0 deletions, n entities, entity stamp
    return sec * 1_000_000_000 + nsec


def decoded(path):
    """topic -> sorted [(stamp, seq, data)] over the flown phases, and the phases' end (ns)."""
    msgs, end = [], 0
    for topic, _, _, data in mcap_messages.messages(path):
        if topic == "mavstack/flight_phase":
            end = max(end, mcap_messages.flight_phase(data)[3])
        msgs.append((topic, data))
    out = {}
    for topic, data in msgs:
        if topic == "mavstack/status":
            continue
        if topic == "mavstack/imu" and struct.unpack_from("<H", data, 4 + IMU_ATTEMPT_OFFSET)[0] != 0:
            continue
        stamp = stamp_of(topic, data)
        if stamp >= end:
            continue
        seq = 0 if topic.startswith("mavstack/scene/") else mcap_messages.header(data)[2]
        out.setdefault(topic, set()).add((stamp, seq, bytes(data)))
    return {t: sorted(v) for t, v in out.items()}, end


def dat_rows(path):
    with open(path) as f:
        return [line.split() for line in f if line.strip() and not line.startswith("#")]


def main():
    mav, scenario, domain, out_dir = sys.argv[1:5]
    os.makedirs(out_dir, exist_ok=True)
    checks = Checks()
    check = checks.check

    recordings, reports = {}, {}
    for c in COMPRESSIONS:
        rec = os.path.join(out_dir, f"compressed_{c}.mcap")
        fly = subprocess.run([mav, "fly", scenario, "--json", "--domain", domain, "--record", rec, "--compression", c],
                             capture_output=True, text=True, timeout=600)
        if fly.returncode != 0:
            print(fly.stderr[-3000:])
            print(f"0 passed, 1 failed: mav fly --compression {c} exited with {fly.returncode}")
            return 1
        print(f"{c}: {os.path.getsize(rec)} bytes")
        report_dir = os.path.join(out_dir, f"report_{c}")
        rep = subprocess.run([mav, "report", rec, "--json", "--out", report_dir], capture_output=True, text=True,
                             timeout=300)
        check(rep.returncode == 0, f"mav report reads the {c} recording (exit {rep.returncode})")
        if rep.returncode != 0:
            print(rep.stderr[-2000:])
            continue
        recordings[c] = decoded(rec)
        reports[c] = (json.loads(rep.stdout), report_dir)

    base, base_end = recordings["none"]
    check(base_end > 0 and len(base) >= 15, f"uncompressed: {len(base)} topics over {base_end * 1e-9:.3f} s of phases")
    for c in COMPRESSIONS[1:]:
        if c not in recordings:
            continue
        other, end = recordings[c]
        check(end == base_end, f"{c}: the same phase windows (end {end} vs {base_end} ns)")
        check(sorted(other) == sorted(base), f"{c}: the same topics")
        for topic in sorted(base):
            a, b = base[topic], other.get(topic, [])
            first = next((i for i, (x, y) in enumerate(zip(a, b)) if x != y), None)
            if first is None and len(a) != len(b):
                first = min(len(a), len(b))
            where = "" if first is None else f", first difference at message {first} " \
                f"(stamp {(a[first] if first < len(a) else b[first])[0]})"
            check(first is None and len(a) > 0, f"{c} {topic}: {len(b)} of {len(a)} messages identical{where}")

    base_report, base_dir = reports["none"]
    for c in COMPRESSIONS[1:]:
        if c not in reports:
            continue
        report, report_dir = reports[c]
        check(report["phases"] == base_report["phases"], f"{c}: mav report's phase table is the uncompressed one's")
        for dat in ("tracking.dat", "estimator.dat", "rotors.dat"):
            a, b = dat_rows(os.path.join(base_dir, dat)), dat_rows(os.path.join(report_dir, dat))
            if not a or not b:
                check(False, f"{c} {dat}: missing or empty")
                continue
            horizon = min(float(a[-1][0]), float(b[-1][0])) - 1.0
            a = [r for r in a if float(r[0]) < horizon]
            b = [r for r in b if float(r[0]) < horizon]
            check(a == b and len(a) > 100, f"{c} {dat}: {len(a)} plot rows identical up to t = {horizon:.2f} s")
    return checks.finish()


if __name__ == "__main__":
    sys.exit(main())
