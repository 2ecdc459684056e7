#!/usr/bin/env python3
"""Forges a malformed LCM log from a good one, as a stranger would.

usage: forge_log.py KIND GOOD_LOG OUT

Prints "N B PROBLEM": the event (counting from 0) and byte where the reader must stop and the
start of what it must say (for the gap case: the state event that exceeds the frame cap).
KIND: int32max, truncated, bad_sync, negative_data_length, negative_channel_length,
channel_nul, channel_nonprintable, number_backwards, time_backwards, gap, huge_time.
"""
import struct
import sys

SYNC = 0xEDA1DA01
HEADER = struct.Struct(">IqqII")  # sync, event number, timestamp, channel length, data length


def events(blob):
    """(offset, number, utime, channel, data) of every event of a well-formed log."""
    out, at = [], 0
    while at < len(blob):
        sync, number, utime, clen, dlen = HEADER.unpack_from(blob, at)
        assert sync == SYNC, f"the good log is not good at byte {at}"
        start = at + HEADER.size
        out.append((at, number, utime, blob[start:start + clen],
                    blob[start + clen:start + clen + dlen]))
        at = start + clen + dlen
    return out


def pack(number, utime, channel, data, sync=SYNC, clen=None, dlen=None):
    clen = len(channel) if clen is None else clen
    dlen = len(data) if dlen is None else dlen
    return HEADER.pack(sync, number, utime, clen & 0xFFFFFFFF, dlen & 0xFFFFFFFF) + channel + data


def main():
    kind, good, out = sys.argv[1:4]
    blob = open(good, "rb").read()
    ev = events(blob)
    assert len(ev) >= 10, "the good log needs at least 10 events"
    k = 5  # the event that gets broken
    if kind == "time_backwards":  # timestamps like lcm-logger's (wall time), not from 0
        blob = b"".join(pack(n, u + 1797317885418293, c, d) for _, n, u, c, d in ev)
        ev = events(blob)
    off, num, ut, ch, data = ev[k]
    end = ev[k + 1][0]
    head, tail = blob[:off], blob[end:]
    if kind == "int32max":
        # The 105-byte file of issue 12: one event announcing INT32_MAX bytes of data.
        o0, n0, u0, c0, d0 = ev[0]
        forged = pack(n0, u0, c0, b"", dlen=0x7FFFFFFF)
        forged += d0[: 105 - len(forged)]
        forged += b"\0" * (105 - len(forged))
        open(out, "wb").write(forged)
        print(f"0 0 data length 2147483647 is not in 0..1048576")
        return
    if kind == "truncated":
        last = ev[-1][0]
        open(out, "wb").write(blob[: last + HEADER.size + 3])
        print(f"{len(ev) - 1} {last} truncated: the file ends inside the channel name")
        return
    if kind in ("gap", "huge_time"):
        # gap: two valid states 10^12 µs apart; huge_time: a state at 2^62 µs (its frame slot
        # arithmetic would overflow int64). Patch utime_sim (after the 8-byte fingerprint) of
        # every state from event k on.
        shift = 10**12 if kind == "gap" else 2**62
        state_channel = next(c for _, _, _, c, _ in ev if c.endswith(b"state"))
        parts, first_late = [], None
        for i, (o, n, u, c, d) in enumerate(ev):
            if c == state_channel and i >= k:
                (t,) = struct.unpack_from(">q", d, 8)
                d = d[:8] + struct.pack(">q", t + shift) + d[16:]
                if first_late is None:
                    first_late = (i, o, t + shift)
            parts.append(pack(n, u, c, d))
        open(out, "wb").write(b"".join(parts))
        print(f"{first_late[0]} {first_late[1]} state sim time {first_late[2]} us is" +
              (" beyond the renderer's range (0..10000000000000 us)" if kind == "huge_time" else ""))
        return
    forged, problem = {
        "bad_sync": (pack(num, ut, ch, data, sync=0xDEADBEEF),
                     "bad sync word 0xDEADBEEF (expected 0xEDA1DA01)"),
        "negative_data_length": (pack(num, ut, ch, data, dlen=-1),
                                 "data length -1 is not in 0..1048576"),
        "negative_channel_length": (pack(num, ut, ch, data, clen=-5),
                                    "channel length -5 is not in 1..255"),
        "channel_nul": (pack(num, ut, ch[:3] + b"\0" + ch[4:], data),
                        "channel name has a NUL byte at position 3"),
        "channel_nonprintable": (pack(num, ut, ch[:2] + b"\n" + ch[3:], data),
                                 "channel name has the non-printable byte 0x0A at position 2"),
        "number_backwards": (pack(ev[k - 2][1], ut, ch, data),
                             f"event number {ev[k - 2][1]} does not increase"),
        "time_backwards": (pack(num, ev[k - 1][2] - 1000001, ch, data),
                           f"timestamp {ev[k - 1][2] - 1000001} us goes back more than"),
    }[kind]
    open(out, "wb").write(head + forged + tail)
    print(f"{k} {off} {problem}")


if __name__ == "__main__":
    main()
