"""The plant's own states from a states.csv written by augtask-log2csv (sourced by the fault
tests). The log may also hold forged states (injected on the state channel) and may have lost
some of the plant's (UDP under load), so: keep one session, positions within the limits, and
seq increasing by at most max_jump (a forged state may claim a far-future seq). Each row has
q and v (the joints' velocities). Motion per tick is |dq| / dseq between consecutive kept states."""
import csv


def plant_states(path, session=None, limit=3.25, max_jump=1000):
    rows, last = [], -1
    for r in csv.DictReader(open(path)):
        if session is not None and int(r["session"]) != session:
            continue
        seq = int(r["seq"])
        if seq <= last or (last >= 0 and seq > last + max_jump):
            continue
        n = sum(1 for k in r if k.startswith("q"))
        q = [float(r[f"q{j+1}"]) for j in range(n)]
        v = [float(r[f"v{j+1}"]) for j in range(n)]
        if max(abs(x) for x in q) > limit:
            continue
        rows.append({"seq": seq, "q": q, "v": v, "holding": int(r["holding"]), "wall": int(r["utime_wall"]),
                     "session": int(r["session"])})
        last = seq
    return rows


def steps_per_tick(rows):
    """(seq, max_j |q_j(k) - q_j(k-1)| / (seq(k) - seq(k-1))) for consecutive kept states."""
    out = []
    for a, b in zip(rows, rows[1:]):
        d = b["seq"] - a["seq"]
        out.append((b["seq"], max(abs(x - y) for x, y in zip(a["q"], b["q"])) / d))
    return out


def applied_forgeries(rows, sent_csv, tol=1e-9):
    """How many plant states sit exactly at the position of a forged command (ideal servo: a
    state equals an applied command's target). Compared joint by joint within tol."""
    forged = [[float(x) for x in line.split(",")] for line in open(sent_csv) if line.strip()]
    keyed = {}
    for f in forged:
        keyed.setdefault(round(f[0], 6), []).append(f)
    hits = 0
    for r in rows:
        for f in keyed.get(round(r["q"][0], 6), []):
            if all(abs(a - b) <= tol for a, b in zip(r["q"], f)):
                hits += 1
                break
    return hits, len(forged)


def plant_statuses(path):
    """The plant's statuses (about 1 Hz, cumulative counters) from a plant_status.csv, as ints."""
    return [{k: int(v) for k, v in r.items()} for r in csv.DictReader(open(path))]


def bracket(statuses, t0, t1):
    """(a, b): the last status at or before t0 and the first at or after t1, t0 and t1 being
    `date +%s.%N` stamps (realtime) of the test's script; a status's utime_wall is the plant's
    CLOCK_MONOTONIC, so the stamps are mapped with the two clocks' offset read now. By time,
    not by position: under a flood the logger may lose statuses, and a window counted in rows
    would slide. a is None if no status came before t0, b if none came after t1."""
    import time
    offset_us = (time.time() - time.monotonic()) * 1e6
    m0, m1 = t0 * 1e6 - offset_us, t1 * 1e6 - offset_us
    before = [i for i, s in enumerate(statuses) if s["utime_wall"] <= m0]
    after = [i for i, s in enumerate(statuses) if s["utime_wall"] >= m1]
    return (before[-1] if before else None), (after[0] if after else None)
