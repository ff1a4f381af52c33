#!/usr/bin/env python3
"""Compares the vehicle_state of a re-run estimator with the recorded one, by header.stamp_ns.

    compare_states.py RECORDED.mcap RERUN.mcap

Exit 0 when at least 80 % of the recorded states have a re-run counterpart and, over the stamps present
in both, the median |dp_W| is below 1e-6 m and at least 90 % agree within 1 mm; else 3 if the re-run
estimator provably got fewer imu samples than recorded (its status counters), else 1. RERUN.mcap holds
vehicle_state and status of the re-run. Python standard library only (tests/support/mcap_messages.py).
"""
import os
import statistics
import struct
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'support'))
from mcap_messages import doubles, header, messages  # noqa: E402

MIN_COVERAGE = 0.80
MAX_MEDIAN_M = 1e-6
AGREE_M = 1e-3
MIN_AGREEING = 0.90

# VehicleState CDR (idl/mavstack/msg/state.idl, header.idl), little endian. Offsets count from the byte
# after the 4-byte encapsulation header, to which CDR alignment is relative: header = 3 x uint64
# (stamp_ns, sample_stamp_ns, seq) at 0, double p_W[3] at 24 (8-aligned), uint32 status_flags after the
# 37 doubles p, v, q, w, a, b_w, b_a, covariance_diag[15].
P_W = 24
FLAGS = 24 + 37 * 8
STATE_INITIALIZING = 1


def status_counters(data):
    """The counters of one ComponentStatus (status.idl): name -> value."""
    body, o = data[4:], 24  # after the header

    def string():
        nonlocal o
        o = -(-o // 4) * 4
        n = struct.unpack_from('<I', body, o)[0]
        o += 4 + n
        return body[o - n:o - 1].decode()

    string(), string()  # component_name, process_name
    o = -(-o // 4) * 4 + 12  # pid, level, flags
    string()  # message
    o = -(-o // 4) * 4
    count = struct.unpack_from('<I', body, o)[0]
    o += 4
    counters = {}
    for _ in range(count):
        name = string()
        o = -(-o // 8) * 8
        counters[name] = struct.unpack_from('<Q', body, o)[0]
        o += 8
    return counters


def read_recording(path):
    """({stamp_ns: (p_W, status_flags)} of the first vehicle_state at each stamp, [imu header.stamp_ns],
    the counters of the last status that has imu_samples (the estimator's) or {})."""
    states, imu, estimator = {}, [], {}
    for topic, _, _, data in messages(path):
        stamp = header(data)[0]
        if topic == 'mavstack/imu':
            imu.append(stamp)
        elif topic == 'mavstack/vehicle_state' and stamp not in states:  # a lockstep re-send repeats one
            states[stamp] = (doubles(data, P_W, 3), struct.unpack_from('<I', data, 4 + FLAGS)[0])
        elif topic == 'mavstack/status':
            counters = status_counters(data)
            if 'imu_samples' in counters:
                estimator = counters
    return states, imu, estimator


def main():
    (recorded, imu, flown), (rerun, _, estimator) = read_recording(sys.argv[1]), read_recording(sys.argv[2])
    imu = set(imu)
    # Each state is stamped with its imu sample: a state without one, the flight's recorder lost that sample.
    print(f'recorded imu {len(imu)}, recorded states whose imu sample is not recorded: {len(set(recorded) - imu)}')
    # Counters of the last heartbeats (2 Hz): the re-run's comes after the replay has ended.
    for name, counters in (('flown', flown), ('re-run', estimator)):
        print(f'{name} estimator: ' + ', '.join(f'{k} {v}' for k, v in counters.items() if v))

    # The EKF is a pure function of the sequence of add_imu/add_pose calls, so equal inputs in equal order
    # give bit-identical states. What may still differ, and why:
    # - when a pose reaches the estimator relative to the imu: two topics, read on two threads, in the
    #   flight as in the re-run. The node holds a pose until the first imu sample after its stamp
    #   (estimation_node.cpp), so which of the two comes first does not matter, unless the pose comes
    #   after that sample too: then it is fused late, at its stamp, and the states published in between
    #   differ; after the re-propagation through the buffered imu they are bit-identical again (isolated
    #   runs of a few ms at pose stamps, "poses_delayed"). A pose later than the buffer (ekf.yaml
    #   buffer_duration, "poses_too_old") is lost to one side only and the two drift apart.
    # - best-effort samples dropped on the way: an imu sample the flight's recorder lost, or one the
    #   re-run estimator did not get because it was descheduled longer than the replay writer's history
    #   covers, makes one filter take a longer step; they do not agree exactly again. Those runs are not
    #   about determinism, the inputs differed: exit 3 so the caller can replay again.
    lost = len(imu) - estimator.get('imu_samples', len(imu))
    common = sorted(set(recorded) & set(rerun))
    coverage = len(common) / len(recorded) if recorded else 0.0
    # Both still initializing: p_W is not an estimate yet on either side, so equal values prove nothing.
    compared = [s for s in common if not (recorded[s][1] & rerun[s][1] & STATE_INITIALIZING)]
    dp = [sum((a - b) ** 2 for a, b in zip(recorded[s][0], rerun[s][0])) ** 0.5 for s in compared]
    median = statistics.median(dp) if dp else float('inf')
    agreeing = sum(d <= AGREE_M for d in dp) / len(dp) if dp else 0.0
    exact = sum(d == 0.0 for d in dp)
    print(f'recorded states {len(recorded)}, re-run {len(rerun)}, in both {len(common)} '
          f'(coverage {100 * coverage:.1f} %), compared {len(compared)} (both initializing: {len(common) - len(compared)})')
    if dp:
        print(f'|dp| median {median:.3g} m, max {max(dp):.3g} m, bit-identical {exact} ({100 * exact / len(dp):.1f} %), '
              f'within 1 mm {100 * agreeing:.2f} %')
        worst = sorted(zip(dp, compared), reverse=True)[:5]
        print('largest |dp| at t = ' + ', '.join(f'{s * 1e-9:.3f} s: {d:.3g} m' for d, s in worst))
    checks = (('coverage >= 80 %', coverage >= MIN_COVERAGE), ('median |dp| < 1e-6 m', median < MAX_MEDIAN_M),
              ('>= 90 % within 1 mm', agreeing >= MIN_AGREEING))
    for what, good in checks:
        print(f'{"ok  " if good else "FAIL"} {what}')
    if all(good for _, good in checks):
        sys.exit(0)
    if lost > 0:
        print(f'the re-run estimator got {lost} fewer imu samples than recorded: its inputs differed')
        sys.exit(3)
    sys.exit(1)


if __name__ == '__main__':
    main()
