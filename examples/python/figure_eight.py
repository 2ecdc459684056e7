#!/usr/bin/env python3
"""Streams a figure-eight to a running controller (reference_t, docs/scenario.md "Reference stream").

The scenario's reference_stream block names two task rows (for example x and z); this script
draws the figure-eight  u = A sin(w t),  v = (A/2) sin(2 w t),  w = 2 pi / period,  in those two
rows around their values at the start, with its rates, at --rate-hz messages per second. It
learns the plant run's session id from the plant's states and the rows' start values from the
controller's status (x_desired before the stream takes over), so it needs no id of its own
unless the scenario names one (reference_stream.publisher_id). Start it beside the pair
(scripts/run in realtime mode); it waits for them. With a shared key (--auth-key FILE, or the
scenario's lcm.auth_key_file, as the pair uses) every message is signed as the C++ processes
sign theirs (docs/security.md "The tag"): HMAC-SHA-512-256, i.e. HMAC-SHA-512 cut to 32 bytes,
over the encoding with its last 32 bytes (the tag field) zeroed.

usage: PYTHONPATH=build/python:build/lcm figure_eight.py SCENARIO.yaml [--build DIR]
         [--lcm-url URL] [--auth-key FILE] [--amplitude M] [--period S] [--rate-hz HZ]
         [--duration S]
"""
import argparse
import hashlib
import hmac
import json
import math
import os
import stat
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
default_build = os.environ.get("AUGTASK_BUILD", os.path.join(here, "..", "..", "build"))


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("scenario")
    p.add_argument("--build", default=default_build, help="build folder (augtask-scenario)")
    p.add_argument("--lcm-url", help="default: the scenario's lcm.url")
    p.add_argument("--auth-key", help="shared key file (default: the scenario's lcm.auth_key_file)")
    p.add_argument("--amplitude", type=float, default=0.05, help="A, m (half the width)")
    p.add_argument("--period", type=float, default=4.0, help="s per figure-eight")
    p.add_argument("--rate-hz", type=float, default=100.0, help="messages per second")
    p.add_argument("--duration", type=float, default=0.0,
                   help="s to publish, then stop (the controller holds); 0: until killed")
    p.add_argument("--wait", type=float, default=30.0, help="s to wait for the pair")
    return p.parse_args()


TAG_BYTES = 32  # reference_t's auth_tag, the last field: the last 32 bytes of the encoding


def load_key(path):
    """The shared key, with the checks the C++ processes make (MessageAuth::FromKeyFile)."""
    make = f"(make one with: head -c 32 /dev/urandom > {path}; chmod 600 {path})"
    try:
        st = os.stat(path)
    except OSError as e:
        sys.exit(f"figure_eight.py: error: {path}: auth key: {e.strerror} {make}")
    if not stat.S_ISREG(st.st_mode):
        sys.exit(f"figure_eight.py: error: {path}: auth key: not a regular file {make}")
    if st.st_mode & 0o077:
        sys.exit(f"figure_eight.py: error: {path}: auth key: permissions {st.st_mode & 0o777:04o} "
                 f"let the group or other users use it (a shared secret must be readable by its "
                 f"owner only) {make}")
    with open(path, "rb") as f:  # a regular file (checked above): at most 33 bytes read
        key = f.read(TAG_BYTES + 1)
    if len(key) != 32:
        sys.exit(f"figure_eight.py: error: {path}: auth key: {len(key)} bytes, not 32 {make}")
    if not any(key):
        sys.exit(f"figure_eight.py: error: {path}: auth key: all zero {make}")
    return key


def sign(encoded, key):
    """The encoding with its tag field set: HMAC-SHA-512-256 with the tag zeroed (crypto_auth)."""
    body = encoded[:-TAG_BYTES] + bytes(TAG_BYTES)
    return body[:-TAG_BYTES] + hmac.new(key, body, hashlib.sha512).digest()[:TAG_BYTES]


def main():
    a = parse_args()
    sys.path[:0] = [os.path.join(a.build, "python"), os.path.join(a.build, "lcm")]
    import lcm
    from augtask_msgs import controller_status_t, joint_state_t, reference_t

    tool = os.path.join(a.build, "tools", "augtask-scenario")
    s = json.loads(subprocess.run([tool, "--json", a.scenario], check=True,
                                  stdout=subprocess.PIPE).stdout)
    stream = s["reference_stream"]
    if not stream or len(stream["rows"]) != 2:
        sys.exit(f"figure_eight.py: {a.scenario}: needs a reference_stream block with two rows")
    w = 2 * math.pi / a.period
    # The peak rate of each row (A w for u, A w for v) must be within the scenario's max_rate,
    # and the figure within max_offset: otherwise the controller rejects every message.
    for r, limit in enumerate(stream["max_rate"]):
        if a.amplitude * w > limit:
            sys.exit(f"figure_eight.py: peak rate {a.amplitude * w:.3g} of row "
                     f"{stream['rows'][r]} above its max_rate {limit}: slower or smaller")
    for r, limit in enumerate(stream["max_offset"]):
        if a.amplitude > limit:
            sys.exit(f"figure_eight.py: amplitude {a.amplitude} above max_offset {limit}")
    key_file = a.auth_key or s["lcm"]["auth_key_file"]
    key = load_key(key_file) if key_file else None
    prefix = s["lcm"]["channel_prefix"]
    lc = lcm.LCM(a.lcm_url or s["lcm"]["url"])
    seen = {}

    def on_state(channel, data):
        seen["session"] = joint_state_t.decode(data).session_id

    def on_status(channel, data):
        m = controller_status_t.decode(data)
        if "centre" not in seen:
            seen["centre"] = [m.x_desired[i] for i in stream["row_indices"]]

    subs = [lc.subscribe(prefix + "state", on_state),
            lc.subscribe(prefix + "controller_status", on_status)]
    deadline = time.monotonic() + a.wait
    while ("session" not in seen or "centre" not in seen) and time.monotonic() < deadline:
        lc.handle_timeout(50)
    if "centre" not in seen:
        sys.exit(f"figure_eight.py: no plant and controller on {prefix}* within {a.wait} s")
    for sub in subs:
        lc.unsubscribe(sub)
    centre = seen["centre"]
    print(f"figure_eight.py: session {seen['session']}, rows {stream['rows']} around "
          f"{centre}, A = {a.amplitude} m, period {a.period} s, {a.rate_hz} Hz, "
          f"{'signed with ' + key_file if key else 'unsigned (no key)'}", flush=True)

    msg = reference_t()
    msg.publisher_id = stream["publisher_id"]
    msg.session_id = seen["session"]
    msg.num_rows = 2
    msg.has_rate = 1
    # lcm-gen's Python leaves a byte array empty (b""), and encode() then writes nothing for it:
    # the 32 tag bytes must be there (zero without a key) for the message to decode.
    msg.auth_tag = bytes(32)
    t0 = time.monotonic()
    k = 0
    last = None
    longest = 0.0  # s, the longest interval between two messages sent
    while a.duration <= 0 or k / a.rate_hz < a.duration:
        t = k / a.rate_hz
        time.sleep(max(0.0, t0 + t - time.monotonic()))
        now = time.monotonic()
        if last is not None:
            longest = max(longest, now - last)
        last = now
        msg.utime_wall = int(now * 1e6)
        msg.seq = k + 1
        msg.value[0] = centre[0] + a.amplitude * math.sin(w * t)
        msg.value[1] = centre[1] + 0.5 * a.amplitude * math.sin(2 * w * t)
        msg.rate[0] = a.amplitude * w * math.cos(w * t)
        msg.rate[1] = a.amplitude * w * math.cos(2 * w * t)
        encoded = msg.encode()
        lc.publish(prefix + "reference", sign(encoded, key) if key else encoded)
        k += 1
    print(f"figure_eight.py: published {k} messages in {time.monotonic() - t0:.2f} s, longest "
          f"interval {1e3 * longest:.1f} ms; stopped")


if __name__ == "__main__":
    main()
