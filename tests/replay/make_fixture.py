#!/usr/bin/env python3
"""Writes a tiny MCAP file for the `mav replay` argument tests: two imu messages on mavstack/imu and one
message on a channel whose schema is not a mavstack type (it must be skipped with a warning).

    make_fixture.py OUT.mcap
"""
import struct
import sys

MAGIC = b'\x89MCAP0\r\n'


def s(text):
    b = text.encode()
    return struct.pack('<I', len(b)) + b


def record(op, body):
    return struct.pack('<BQ', op, len(body)) + body


def main():
    # CDR LE encapsulation, header, gyro_B, accel_B, lockstep_attempt (uint16), lockstep_call (octet): all zero
    imu = b'\x00\x01\x00\x00' + bytes(24 + 6 * 8 + 2 + 1)
    out = MAGIC + record(0x01, s('') + s('make_fixture.py'))
    out += record(0x03, struct.pack('<H', 1) + s('mavstack::msg::ImuSample') + s('omgidl') + s(''))
    out += record(0x03, struct.pack('<H', 2) + s('other::Thing') + s('omgidl') + s(''))
    out += record(0x04, struct.pack('<HH', 0, 1) + s('mavstack/imu') + s('cdr') + struct.pack('<I', 0))
    out += record(0x04, struct.pack('<HH', 1, 2) + s('other/thing') + s('cdr') + struct.pack('<I', 0))
    for i, (channel, t) in enumerate([(0, 1_000_000), (1, 1_500_000), (0, 2_000_000)]):
        out += record(0x05, struct.pack('<HIQQ', channel, i + 1, t, t) + imu)
    out += record(0x02, struct.pack('<QQI', 0, 0, 0)) + MAGIC
    open(sys.argv[1], 'wb').write(out)


if __name__ == '__main__':
    main()
