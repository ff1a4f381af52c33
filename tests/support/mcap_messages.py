"""Minimal reader of the MCAP files mav's recorder writes, for test scripts.

messages(path) yields (topic, log_time_ns, publish_time_ns, data) in file order; data is the CDR sample
with its 4-byte encapsulation header. header(data) -> (stamp_ns, sample_stamp_ns, seq).

Chunks may be uncompressed, zstd or lz4 (the recorder's default is zstd). They are decompressed with the
`zstd` and `lz4` command-line tools (Debian packages zstd and lz4, scripts/install-deps.sh): the test
interpreter need not be Debian's python3, so python3-zstandard may not be importable by it."""
import struct
import subprocess

_TOOLS = {"zstd": ["zstd", "-d", "-c", "-q"], "lz4": ["lz4", "-d", "-c", "-q"]}


def _decompress(compression, data, size):
    if compression not in _TOOLS:
        raise ValueError(f"unsupported MCAP chunk compression '{compression}' (known: zstd, lz4)")
    try:
        out = subprocess.run(_TOOLS[compression], input=data, capture_output=True, check=True).stdout
    except FileNotFoundError as e:
        raise RuntimeError(f"'{_TOOLS[compression][0]}' not found: install the Debian package "
                           f"{compression} (scripts/install-deps.sh)") from e
    if len(out) != size:
        raise ValueError(f"{compression} chunk: {len(out)} bytes decompressed, {size} expected")
    return out


def messages(path):
    b = open(path, "rb").read()
    if b[:8] != b"\x89MCAP0\r\n":
        raise ValueError(f"{path}: not an MCAP file")
    channels = {}

    def records(b, p, end):
        while end - p >= 9:
            op, length = b[p], struct.unpack_from("<Q", b, p + 1)[0]
            body = p + 9
            if body + length > end:
                return  # cut short (kill -9): what came before stands
            if op == 0x04:  # channel: id, schema id, topic
                cid = struct.unpack_from("<H", b, body)[0]
                n = struct.unpack_from("<I", b, body + 4)[0]
                channels[cid] = b[body + 8:body + 8 + n].decode()
            elif op == 0x05:  # message: channel, sequence, log time, publish time, data
                cid, _, log, pub = struct.unpack_from("<HIQQ", b, body)
                yield channels.get(cid, str(cid)), log, pub, b[body + 22:body + length]
            elif op == 0x06:  # chunk: start, end, uncompressed size, crc, compression, records
                uncompressed = struct.unpack_from("<Q", b, body + 16)[0]
                q = body + 28
                n = struct.unpack_from("<I", b, q)[0]
                compression = b[q + 4:q + 4 + n].decode()
                q += 4 + n
                size = struct.unpack_from("<Q", b, q)[0]
                if compression:
                    inner = _decompress(compression, b[q + 8:q + 8 + size], uncompressed)
                    yield from records(inner, 0, len(inner))
                else:
                    yield from records(b, q + 8, q + 8 + size)
            p = body + length

    yield from records(b, 8, len(b))


def header(data):
    return struct.unpack_from("<QQQ", data, 4)


def doubles(data, offset, count):
    """`count` little-endian doubles at byte `offset` of the message body (after the encapsulation header)."""
    return struct.unpack_from(f"<{count}d", data, 4 + offset)


def flight_phase(data):
    """FlightPhase -> (index, name, start_ns, end_ns): header, string scenario, uint16 index, string name, ..."""
    body = data[4:]

    def align(p, n):
        return (p + n - 1) // n * n

    def string(p):
        p = align(p, 4)
        n = struct.unpack_from("<I", body, p)[0]
        return body[p + 4:p + 4 + n - 1].decode(), p + 4 + n

    _, p = string(24)
    p = align(p, 2)
    index = struct.unpack_from("<H", body, p)[0]
    name, p = string(p + 2)
    p = align(p, 8)
    start, end = struct.unpack_from("<QQ", body, p)
    return index, name, start, end
