"""What real-time settings took effect: probe.txt (read from /proc half-way through each case)
and the 'real-time set-up:' line a process printed."""

import os

POLICY_NAMES = {"0": "SCHED_OTHER", "1": "SCHED_FIFO", "2": "SCHED_RR", "3": "SCHED_BATCH",
                "5": "SCHED_IDLE", "6": "SCHED_DEADLINE"}


def read_probe(path):
    """probe.txt: 'label pid tid comm policy rt_priority cpus vmlck_kb' per thread."""
    rows = []
    if not os.path.exists(path):
        return rows
    with open(path) as f:
        for line in f:
            parts = line.split()
            if len(parts) != 8:
                continue
            label, pid, tid, comm, policy, prio, cpus, vmlck = parts
            rows.append({"label": label, "pid": pid, "tid": tid, "comm": comm,
                         "policy": POLICY_NAMES.get(policy, policy), "rt_priority": prio,
                         "cpus": cpus, "vmlck_kb": vmlck})
    return rows


def describe_probe(rows, label):
    """What one process's threads got, e.g. 'main thread SCHED_FIFO 80 on CPU 0; 1 other thread
    SCHED_OTHER on CPU 0-1; VmLck 1234 kB'."""
    threads = [r for r in rows if r["label"] == label]
    if not threads:
        return None
    if threads[0]["policy"] == "gone":
        return "exited before the probe"

    def what(r):
        prio = f" {r['rt_priority']}" if r["policy"] in ("SCHED_FIFO", "SCHED_RR") else ""
        return f"{r['policy']}{prio} on CPU {r['cpus']}"
    main = [r for r in threads if r["tid"] == r["pid"]]
    others = {}
    for r in threads:
        if r["tid"] != r["pid"]:
            key = what(r) + (" (the loop log's printer)" if r["comm"] == LOOP_LOG_THREAD else "")
            others[key] = others.get(key, 0) + 1
    parts = [f"main thread {what(main[0])}"] if main else []
    for w, n in others.items():
        parts.append(f"{n} other thread{'s' if n > 1 else ''} {w}")
    return ", ".join(parts) + f", VmLck {threads[0]['vmlck_kb']} kB"


# transport/loop_log.cc names its printer thread so: SCHED_OTHER on purpose (it does the loop's
# terminal I/O), not a thread the loop's messages pass through.
LOOP_LOG_THREAD = "loop-log"


def threads_not_rt(rows, label):
    """Threads of the process that are not SCHED_FIFO/RR (e.g. LCM's receive thread), apart
    from the loop log's printer."""
    return sum(1 for r in rows if r["label"] == label and r["policy"] != "gone"
               and r["policy"] not in ("SCHED_FIFO", "SCHED_RR")
               and r["comm"] != LOOP_LOG_THREAD)


def rt_probe_ok(rows, label, cpus_expected, prio, main_thread=False):
    """True when memory is locked (VmLck > 0) and the measuring threads run SCHED_FIFO at prio,
    pinned as expected: the main thread on cpus_expected[0] (main_thread=True: plant,
    controller), or one FIFO thread on each of cpus_expected (cyclictest)."""
    threads = [r for r in rows if r["label"] == label and r["policy"] != "gone"]
    if not threads:
        return False
    locked = all(r["vmlck_kb"].isdigit() and int(r["vmlck_kb"]) > 0 for r in threads)
    fifo = [r for r in threads if r["policy"] == "SCHED_FIFO" and r["rt_priority"] == str(prio)]
    if main_thread:
        main = [r for r in fifo if r["tid"] == r["pid"]]
        return locked and len(main) == 1 and main[0]["cpus"] == str(cpus_expected[0])
    got = sorted(r["cpus"] for r in fifo)
    return locked and got == sorted(str(c) for c in cpus_expected)


def self_reported_rt(log_path, prefix):
    """The 'real-time set-up: ...' line a process printed, or None."""
    if not os.path.exists(log_path):
        return None
    with open(log_path, errors="replace") as f:
        for line in f:
            if line.startswith(prefix) and "real-time set-up:" in line:
                return line.split("real-time set-up:", 1)[1].strip()
    return None
