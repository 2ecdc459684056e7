#!/usr/bin/python3
"""Aggregates a scripts/jitter run into DIR/report.json, DIR/report.md and histogram PNGs.

usage: scripts/jitter_report.py DIR [--no-plots]

DIR holds suite.json, machine.txt and slice<k>/<case>/ for the cases
  baseline  cyclictest.json (per-thread µs histograms), cyclictest.hist, probe.txt, env.json
  loop      plant.json, plant_hist.csv (period, wakeup, rtt), controller.json,
            controller_hist.csv (compute), controller.log, probe.txt, env.json
  loaded    the same as loop, plus render.log
Histograms are 1 µs bins (bin b holds [b, b+1) µs; the last bin, 99999, holds everything
≥ 100 ms). Percentiles are exact to the bin: the p-quantile is the upper edge of the bin holding
the ⌈p·n⌉-th smallest sample (rank computed in exact rational arithmetic), capped at the exact
maximum, and the maximum itself where that bin is the open last one. This is the convention of
augtask::LatencyHistogram::PercentileNs, so single-run figures equal the processes' own.

Every input problem ends the script with a one-line message on stderr and exit code 2.
"""

import argparse
import json
import math
import os
import re
import sys
from fractions import Fraction

LAST_BIN = 99999  # µs; holds every sample >= 100 ms (as in transport/timing_stats.h)
PERIOD_US = 1000  # the loop's and cyclictest's period
CASES = ("baseline", "loop", "loaded")
CASE_TITLES = {"baseline": "baseline (cyclictest)", "loop": "loop", "loaded": "loop + render"}
POLICY_NAMES = {"0": "SCHED_OTHER", "1": "SCHED_FIFO", "2": "SCHED_RR", "3": "SCHED_BATCH",
                "5": "SCHED_IDLE", "6": "SCHED_DEADLINE"}
TARGETS = {
    "miss_rate_over_baseline": 1.5,  # loop miss rate <= 1.5 x baseline's >= 1 ms rate
    "rtt_p50_us": 100.0,
    "compute_p999_us": 5.0,
    "render_adds": 0.10,  # loaded miss rate <= 1.1 x unloaded
    "render_fps": 25.0,  # live frames written per second (640x480, no MSAA, 30 asked)
}


class InputError(Exception):
    """A missing or malformed input file; reported as one line, exit code 2."""


# ---------------------------------------------------------------------------------------------
# Histograms: dict bin_us (int, lower edge) -> count (int).

def hist_total(hist):
    """Number of samples in a histogram."""
    return sum(hist.values())


def merge_hists(hists):
    """Sum of several histograms (a new dict)."""
    out = {}
    for h in hists:
        for b, c in h.items():
            out[b] = out.get(b, 0) + c
    return out


def quantile_rank(p, n, exact=True):
    """1-based rank of the p-quantile of n samples: ⌈p·n⌉, at least 1. exact=False computes it
    in double precision like the C++ LatencyHistogram (which can be one off, e.g. 0.07·100)."""
    if not 0 <= p <= 1:
        raise ValueError(f"quantile {p} is not in [0, 1]")
    if exact:
        need = math.ceil(Fraction(str(p)) * n)
    else:
        need = math.ceil(p * n)
    return max(1, need)


def percentile(hist, p, max_value=None, exact=True):
    """The p-quantile (µs) of a histogram, exact to the bin: the upper edge of the bin that holds
    the ⌈p·n⌉-th smallest sample, capped at max_value (the exact maximum, µs, if known); for the
    open last bin, max_value (or that bin's lower edge when unknown). None when empty."""
    n = hist_total(hist)
    if n == 0:
        return None
    need = quantile_rank(p, n, exact)
    seen = 0
    for b in sorted(hist):
        seen += hist[b]
        if seen >= need:
            if b >= LAST_BIN:
                return max_value if max_value is not None else float(b)
            edge = float(b + 1)
            return min(edge, max_value) if max_value is not None else edge
    raise AssertionError("unreachable: rank beyond the total")


def count_at_least(hist, threshold_us):
    """Samples in bins at or above threshold_us (i.e. >= threshold to the bin)."""
    return sum(c for b, c in hist.items() if b >= threshold_us)


def hist_max(hist):
    """Upper bound of the largest sample known from the bins alone (µs), None when empty."""
    return float(max(hist) + 1) if hist else None


def stats(hist, max_value=None, period=False):
    """Samples, p50/p99/p99.9/max (µs) and counts >= 0.5 and >= 1 ms of one histogram. For a
    histogram of periods (period=True), 'late' means >= 2 ms (a period 1 ms too long)."""
    n = hist_total(hist)
    mx = max_value if max_value is not None else hist_max(hist)
    ge_1ms = count_at_least(hist, PERIOD_US)
    ge_half = count_at_least(hist, PERIOD_US // 2)
    extra = {}
    if period:
        late = count_at_least(hist, 2 * PERIOD_US)
        extra = {"ge_2ms": late, "ge_2ms_rate": late / n if n else None}
    return extra | {
        "samples": n,
        "p50_us": percentile(hist, 0.5, mx),
        "p99_us": percentile(hist, 0.99, mx),
        "p999_us": percentile(hist, 0.999, mx),
        "max_us": mx if n else None,
        "ge_1ms": ge_1ms,
        "ge_1ms_rate": ge_1ms / n if n else None,
        "ge_half_period": ge_half,
        "ge_half_period_rate": ge_half / n if n else None,
    }


# ---------------------------------------------------------------------------------------------
# Readers

def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except OSError as e:
        raise InputError(f"cannot read {path}: {e.strerror}") from e
    except json.JSONDecodeError as e:
        raise InputError(f"{path} is not JSON: {e}") from e


def read_hist_csv(path):
    """The processes' histogram CSV (name,bin_us,count) -> {name: hist}."""
    out = {}
    try:
        with open(path) as f:
            header = f.readline().strip()
            if header != "name,bin_us,count":
                raise InputError(f"{path}: header is {header!r}, expected 'name,bin_us,count'")
            for i, line in enumerate(f, start=2):
                line = line.strip()
                if not line:
                    continue
                parts = line.split(",")
                try:
                    name, b, c = parts[0], int(parts[1]), int(parts[2])
                except (IndexError, ValueError) as e:
                    raise InputError(f"{path}:{i}: bad row {line!r}") from e
                if b < 0 or c < 0 or b > LAST_BIN:
                    raise InputError(f"{path}:{i}: bin or count out of range: {line!r}")
                h = out.setdefault(name, {})
                h[b] = h.get(b, 0) + c
    except OSError as e:
        raise InputError(f"cannot read {path}: {e.strerror}") from e
    return out


def read_cyclictest(case_dir):
    """cyclictest's JSON and its --histfile -> list of threads {cpu, cycles, max_us, hist,
    overflows, histfile_matches}. Samples beyond the histogram (overflows) go to the last bin."""
    js = read_json(os.path.join(case_dir, "cyclictest.json"))
    try:
        threads_js = js["thread"]
        n = int(js["num_threads"])
    except (KeyError, TypeError, ValueError) as e:
        raise InputError(f"{case_dir}/cyclictest.json has no thread data") from e
    # The text histogram: rows "bin count0 count1", then "# Histogram Overflows: a b".
    path = os.path.join(case_dir, "cyclictest.hist")
    text_hists = [dict() for _ in range(n)]
    overflows = [0] * n
    try:
        with open(path) as f:
            for line in f:
                if line.startswith("# Histogram Overflows:"):
                    overflows = [int(x) for x in line.split(":", 1)[1].split()]
                elif line and line[0].isdigit():
                    parts = line.split()
                    b = int(parts[0])
                    for j in range(n):
                        c = int(parts[1 + j])
                        if c:
                            text_hists[j][b] = c
    except OSError as e:
        raise InputError(f"cannot read {path}: {e.strerror}") from e
    except (ValueError, IndexError) as e:
        raise InputError(f"{path}: malformed histogram row") from e
    threads = []
    for j in range(n):
        t = threads_js.get(str(j))
        if t is None:
            raise InputError(f"{case_dir}/cyclictest.json: no thread {j}")
        hist = {int(b): int(c) for b, c in t.get("histogram", {}).items() if int(c)}
        cycles = int(t["cycles"])
        ovf = overflows[j] if j < len(overflows) else 0
        threads.append({
            "cpu": int(t.get("cpu", j)),
            "cycles": cycles,
            "max_us": float(t["max"]),
            "hist_in_range": hist,
            "overflows": ovf,
            "histfile_matches_json": hist == text_hists[j],
        })
        full = dict(hist)
        if ovf:
            full[LAST_BIN] = full.get(LAST_BIN, 0) + ovf
        threads[-1]["hist"] = full
    return js, threads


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


def read_render_log(path):
    """Frames written and dropped, from the renderer's final line."""
    if not os.path.exists(path):
        return None
    last = None
    with open(path, errors="replace") as f:
        for line in f:
            m = re.search(r"frames written (\d+), dropped (\d+), slots (\d+)", line)
            if m:
                last = {"frames_written": int(m[1]), "frames_dropped": int(m[2]),
                        "frame_slots": int(m[3])}
    return last


# ---------------------------------------------------------------------------------------------
# Aggregation

REQUIRED_PLANT = ("ticks", "ticks_on_time", "deadline_misses", "deadline_misses_in_stall",
                  "miss_episodes", "miss_episodes_in_stall", "longest_miss_run",
                  "ticks_holding", "skipped_cycles", "late_commands", "rejected_commands",
                  "watchdog_trips", "rtt_samples", "mlock_ok", "fifo_ok", "affinity_ok",
                  "rt_setup", "wakeup_max_ns", "period_max_ns", "rtt_max_us",
                  "wakeup_p50_ns", "wakeup_p99_ns", "period_p50_ns", "period_p99_ns")
REQUIRED_CONTROLLER = ("ticks", "compute_p50_ns", "compute_p99_ns", "compute_p999_ns",
                       "compute_max_ns")


def need_keys(d, keys, where):
    missing = [k for k in keys if k not in d]
    if missing:
        raise InputError(f"{where} lacks {', '.join(missing)}")


def slice_dirs(root):
    dirs = []
    for name in os.listdir(root):
        m = re.fullmatch(r"slice(\d+)", name)
        if m and os.path.isdir(os.path.join(root, name)):
            dirs.append((int(m[1]), os.path.join(root, name)))
    return [d for _, d in sorted(dirs)]


def clk_tck():
    try:
        return os.sysconf("SC_CLK_TCK")
    except (ValueError, OSError):
        return 100


def env_summary(envs):
    """Load averages and steal time (ms per CPU) over the slices of one case."""
    def total(key):
        out = {}
        for e in envs:
            for cpu, j in e.get(key, {}).items():
                out[cpu] = out.get(cpu, 0) + j
        return dict(sorted(out.items()))
    steal, busy, idle = total("steal_jiffies"), total("busy_jiffies"), total("idle_jiffies")
    tck = clk_tck()
    # Busy share of each CPU (everything: the case's own processes and any neighbour).
    busy_pct = {cpu: 100.0 * busy[cpu] / (busy[cpu] + idle.get(cpu, 0) + steal.get(cpu, 0))
                for cpu in busy if busy[cpu] + idle.get(cpu, 0) + steal.get(cpu, 0) > 0}
    return {
        "loadavg_begin": [e.get("loadavg_begin") for e in envs],
        "loadavg_end": [e.get("loadavg_end") for e in envs],
        "steal_ms": {cpu: j * 1000.0 / tck for cpu, j in steal.items()},
        "cpu_busy_pct": busy_pct,
        "wall_s": sum(e.get("wall_s", 0.0) for e in envs),
    }


def aggregate_baseline(dirs, prio, cpus):
    threads_by_cpu = {}
    checks = []
    envs, probes = [], []
    for d in dirs:
        js, threads = read_cyclictest(d)
        for t in threads:
            threads_by_cpu.setdefault(t["cpu"], []).append(t)
            total_in_range = hist_total(t["hist_in_range"])
            checks.append({
                "where": d, "cpu": t["cpu"],
                "histogram_plus_overflows_equals_cycles":
                    total_in_range + t["overflows"] == t["cycles"],
                "histfile_matches_json": t["histfile_matches_json"],
            })
        envs.append(read_json(os.path.join(d, "env.json")))
        rows = read_probe(os.path.join(d, "probe.txt"))
        probes.append({"slice": d, "cyclictest": describe_probe(rows, "cyclictest"),
                       "ok": rt_probe_ok(rows, "cyclictest", cpus, prio)})
    per_thread = {}
    for cpu, ts in sorted(threads_by_cpu.items()):
        h = merge_hists(t["hist"] for t in ts)
        s = stats(h, max(t["max_us"] for t in ts))
        s["cycles"] = sum(t["cycles"] for t in ts)
        s["overflows"] = sum(t["overflows"] for t in ts)
        s["hist"] = h
        per_thread[f"cpu{cpu}"] = s
    combined_h = merge_hists(s["hist"] for s in per_thread.values())
    combined = stats(combined_h, max(s["max_us"] for s in per_thread.values()))
    combined["ge_1ms_rate_95ci"] = wilson(combined["ge_1ms"], combined["samples"])
    per_slice = []
    for d in dirs:
        _, threads = read_cyclictest(d)
        h = merge_hists(t["hist"] for t in threads)
        n = hist_total(h)
        per_slice.append({"ge_1ms": count_at_least(h, PERIOD_US), "samples": n,
                          "ge_1ms_rate": count_at_least(h, PERIOD_US) / n if n else None})
    return {
        "threads": {k: {kk: vv for kk, vv in v.items() if kk != "hist"}
                    for k, v in per_thread.items()},
        "combined": combined,
        "either_cpu_ge_1ms_rate": sum(v["ge_1ms_rate"] or 0 for v in per_thread.values()),
        "rt_effective": {"probed": probes, "ok": all(p["ok"] for p in probes)},
        "environment": env_summary(envs),
        "per_slice": per_slice,
    }, {"cpu%d" % c: merge_hists(t["hist"] for t in ts) for c, ts in threads_by_cpu.items()}, \
        checks


def aggregate_loop(dirs, case, prio, cpu_plant, cpu_controller):
    plants, controllers, envs = [], [], []
    h_wake, h_period, h_rtt, h_compute = [], [], [], []
    checks, probes, per_slice, renders = [], [], [], []
    for d in dirs:
        p = read_json(os.path.join(d, "plant.json"))
        need_keys(p, REQUIRED_PLANT, f"{d}/plant.json")
        c = read_json(os.path.join(d, "controller.json"))
        need_keys(c, REQUIRED_CONTROLLER, f"{d}/controller.json")
        ph = read_hist_csv(os.path.join(d, "plant_hist.csv"))
        ch = read_hist_csv(os.path.join(d, "controller_hist.csv"))
        wake, period, rtt = ph.get("wakeup", {}), ph.get("period", {}), ph.get("rtt", {})
        compute = ch.get("compute", {})
        plants.append(p)
        controllers.append(c)
        h_wake.append(wake)
        h_period.append(period)
        h_rtt.append(rtt)
        h_compute.append(compute)
        envs.append(read_json(os.path.join(d, "env.json")))
        # The counters add up; every histogram holds exactly its samples.
        ticks, skipped = p["ticks"], p["skipped_cycles"]
        period_sum_low = sum(b * n for b, n in period.items())  # lower edges: <= true sum
        expected_us = (ticks + skipped) * PERIOD_US
        last_wake_us = p["wakeup_max_ns"] / 1000.0
        checks.append({
            "where": d,
            "ticks_equal_on_time_plus_misses_plus_holding":
                ticks == p["ticks_on_time"] + p["deadline_misses"] + p["ticks_holding"],
            "wakeup_histogram_total_equals_ticks": hist_total(wake) == ticks,
            "period_histogram_total_equals_ticks": hist_total(period) == ticks,
            "rtt_histogram_total_equals_rtt_samples": hist_total(rtt) == p["rtt_samples"],
            "compute_histogram_total_equals_controller_ticks":
                hist_total(compute) == c["ticks"],
            # Sum of periods = last wake-up - start = (ticks + skipped) periods + the last
            # wake-up's latency; binning loses < 1 µs per period.
            "periods_elapsed_equal_ticks_plus_skipped":
                period_sum_low <= expected_us + last_wake_us + 1
                and period_sum_low + ticks >= expected_us,
            "misses_in_stall_at_most_misses":
                0 <= p["deadline_misses_in_stall"] <= p["deadline_misses"],
            "miss_episodes_add_up":
                0 <= p["miss_episodes_in_stall"] <= p["miss_episodes"] <= p["deadline_misses"]
                and (p["longest_miss_run"] > 0) == (p["deadline_misses"] > 0)
                and p["longest_miss_run"] * max(p["miss_episodes"], 1) >= p["deadline_misses"],
            # The processes' own percentiles, recomputed from their CSVs (C++ double rank).
            "plant_percentiles_match_csv": single_run_matches(p, wake, period),
            "controller_percentiles_match_csv": (
                round((percentile(compute, 0.5, c["compute_max_ns"] / 1e3, False) or 0) * 1e3)
                == c["compute_p50_ns"]
                and round((percentile(compute, 0.99, c["compute_max_ns"] / 1e3, False) or 0)
                          * 1e3) == c["compute_p99_ns"]
                and round((percentile(compute, 0.999, c["compute_max_ns"] / 1e3, False) or 0)
                          * 1e3) == c["compute_p999_ns"]),
        })
        rows = read_probe(os.path.join(d, "probe.txt"))
        ctl_self = self_reported_rt(os.path.join(d, "controller.log"), "augtask-controller")
        probes.append({
            "slice": d,
            "plant_self_reported": p["rt_setup"],
            "plant_probed": describe_probe(rows, "plant"),
            "controller_self_reported": ctl_self,
            "controller_probed": describe_probe(rows, "controller"),
            "render_probed": describe_probe(rows, "render"),
            "plant_threads_not_rt": threads_not_rt(rows, "plant"),
            "controller_threads_not_rt": threads_not_rt(rows, "controller"),
            "ok": bool(p["mlock_ok"] and p["fifo_ok"] and p["affinity_ok"]
                       and rt_probe_ok(rows, "plant", [cpu_plant], prio, True)
                       and rt_probe_ok(rows, "controller", [cpu_controller], prio, True)),
        })
        engaged = p["ticks_on_time"] + p["deadline_misses"]
        per_slice.append({"engaged_ticks": engaged, "deadline_misses": p["deadline_misses"],
                          "miss_rate": p["deadline_misses"] / engaged if engaged else None})
        if case == "loaded":
            renders.append(read_render_log(os.path.join(d, "render.log")))

    def total(key, src=plants):
        return sum(x[key] for x in src)
    ticks = total("ticks")
    on_time = total("ticks_on_time")
    misses = total("deadline_misses")
    in_stall = total("deadline_misses_in_stall")
    engaged = on_time + misses
    rate = (lambda k: k / engaged if engaged else None)
    out = {
        "plant_wakeup": stats(merge_hists(h_wake), max(x["wakeup_max_ns"] for x in plants) / 1e3),
        "plant_period": stats(merge_hists(h_period), max(x["period_max_ns"] for x in plants) / 1e3,
                              period=True),
        # The plant keeps the round trip's maximum only to the µs (rtt_max_us, truncated):
        # its max here is the upper edge of its bin, like every other round-trip figure.
        "round_trip": stats(merge_hists(h_rtt), None),
        "controller_compute": stats(merge_hists(h_compute),
                                    max(x["compute_max_ns"] for x in controllers) / 1e3),
        "ticks": ticks,
        "ticks_on_time": on_time,
        "ticks_holding": total("ticks_holding"),
        "engaged_ticks": engaged,
        "deadline_misses": misses,
        "miss_rate": rate(misses),
        "miss_rate_95ci": wilson(misses, engaged),
        "misses_in_stall": in_stall,
        "misses_in_stall_rate": rate(in_stall),
        "misses_own": misses - in_stall,
        "misses_own_rate": rate(misses - in_stall),
        # Runs of consecutive misses: one stall of the controller's vCPU misses many ticks in one
        # episode, as cyclictest counts one late wake-up per stall.
        "miss_episodes": total("miss_episodes"),
        "miss_episodes_in_stall": total("miss_episodes_in_stall"),
        "longest_miss_run": max(x["longest_miss_run"] for x in plants),
        "skipped_cycles": total("skipped_cycles"),
        "periods_elapsed": ticks + total("skipped_cycles"),
        "late_commands": total("late_commands"),
        "rejected_commands": total("rejected_commands"),
        "watchdog_trips": total("watchdog_trips"),
        "rtt_samples": total("rtt_samples"),
        "controller_ticks": total("ticks", controllers),
        "rt_effective": {"probed": probes, "ok": all(x["ok"] for x in probes)},
        "environment": env_summary(envs),
        "per_slice": per_slice,
    }
    if case == "loaded":
        valid = [r for r in renders if r]
        out["render"] = {k: sum(r[k] for r in valid) for k in
                         ("frames_written", "frames_dropped", "frame_slots")} if valid else None
    hists = {"wakeup": merge_hists(h_wake), "period": merge_hists(h_period),
             "rtt": merge_hists(h_rtt), "compute": merge_hists(h_compute)}
    return out, hists, checks


def single_run_matches(p, wake, period):
    """The plant's own p50/p99 (ns) equal the ones recomputed from its CSV."""
    pairs = [(wake, 0.5, p["wakeup_p50_ns"], p["wakeup_max_ns"]),
             (wake, 0.99, p["wakeup_p99_ns"], p["wakeup_max_ns"]),
             (period, 0.5, p["period_p50_ns"], p["period_max_ns"]),
             (period, 0.99, p["period_p99_ns"], p["period_max_ns"])]
    for h, q, reported, mx in pairs:
        v = percentile(h, q, mx / 1e3, exact=False)
        if v is None or round(v * 1e3) != reported:
            return False
    return True


def wilson(k, n, z=1.96):
    """95% Wilson score interval [lo, hi] of a rate k/n (None when n is 0): how far a measured
    miss rate may be from the true one by chance alone."""
    if not n:
        return None
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return [max(0.0, c - h), min(1.0, c + h)]


def ratio(a, b):
    """a / b, or None when undefined (b zero or missing)."""
    if a is None or b is None or b == 0:
        return None
    return a / b


def evaluate_targets(rep):
    base_rate = rep["baseline"]["combined"]["ge_1ms_rate"]
    loop = rep.get("loop")
    loaded = rep.get("loaded")
    targets = []
    if loop:
        r = loop["miss_rate"]
        if base_rate:
            met = r <= TARGETS["miss_rate_over_baseline"] * base_rate
        else:
            met = r == 0
        targets.append({"target": "loop deadline-miss rate <= 1.5 x baseline's >= 1 ms rate",
                        "measured": ratio(r, base_rate), "unit": "x",
                        "detail": f"{pct(r)} vs {pct(base_rate)}", "met": bool(met)})
        p50 = loop["round_trip"]["p50_us"]
        targets.append({"target": "median round trip <= 100 us", "measured": p50, "unit": "us",
                        "detail": f"p50 {fmt_us(p50)} us", "met": p50 is not None
                        and p50 <= TARGETS["rtt_p50_us"]})
        c = loop["controller_compute"]["p999_us"]
        targets.append({"target": "controller compute p99.9 <= 5 us", "measured": c,
                        "unit": "us", "detail": f"p99.9 {fmt_us(c)} us",
                        "met": c is not None and c <= TARGETS["compute_p999_us"]})
    if loop and loaded:
        a, b = loop["miss_rate"], loaded["miss_rate"]
        met = (b <= a * (1 + TARGETS["render_adds"])) if a else b == 0
        targets.append({"target": "rendering adds <= 10% to the miss rate",
                        "measured": ratio(b, a), "unit": "x",
                        "detail": f"{pct(b)} with render vs {pct(a)} without", "met": bool(met)})
    r = (loaded or {}).get("render")
    if r and r["frame_slots"]:
        # Slots are 1/30 s of sim time (realtime: of wall time): written per second of the run.
        fps = 30.0 * r["frames_written"] / r["frame_slots"]
        targets.append({"target": "live render >= 25 fps written (640x480, no MSAA)",
                        "measured": fps, "unit": "fps",
                        "detail": f"{r['frames_written']} written, {r['frames_dropped']} dropped "
                                  f"of {r['frame_slots']} slots", "met": fps >= TARGETS["render_fps"]})
    return targets


# ---------------------------------------------------------------------------------------------
# Formatting

def fmt_us(v):
    if v is None:
        return "–"
    if abs(v - round(v)) < 1e-9:
        return f"{v:.0f}"
    return f"{v:.1f}"


def pct(r):
    if r is None:
        return "–"
    return f"{100 * r:.3f}%"


def fmt_ratio(r):
    return "–" if r is None else f"{r:.2f}×"


def latency_row(name, s):
    late = "ge_2ms" if "ge_2ms" in s else "ge_1ms"  # a period is late at >= 2 ms
    return (f"| {name} | {s['samples']} | {fmt_us(s['p50_us'])} | {fmt_us(s['p99_us'])} | "
            f"{fmt_us(s['p999_us'])} | {fmt_us(s['max_us'])} | {s[late]} "
            f"({pct(s[late + '_rate'])}) |")


def markdown(rep):
    lines = []
    suite = rep["suite"]
    lines.append(f"# Timing jitter, {suite.get('date', '?')}")
    lines.append("")
    lines.append(f"`{suite.get('command', 'scripts/jitter')}`: {suite['slices']} slice(s) of "
                 f"{suite['slice_s']} s per case, interleaved; {suite.get('kernel', '')}, "
                 f"{suite.get('nproc', '?')} CPUs"
                 + (f", commit {suite['commit']}" if suite.get("commit") else "")
                 + f"; load average at start {suite.get('loadavg_begin')}"
                 f", at end {suite.get('loadavg_end')}."
                 + (" Plant and controller started under `chrt -f`/`taskset` "
                    "(`--rt-all-threads`): every thread real-time and pinned."
                    if suite.get("rt_all_threads") else "")
                 + (" /dev/cpu_dma_latency held at 0 during all cases (`--pm-qos`)."
                    if suite.get("pm_qos") else ""))
    lines.append("")
    lines.append("Latencies in µs (1 µs bins; percentiles exact to the bin). The last column "
                 "counts samples ≥ 1 ms (periods ≥ 2 ms).")
    lines.append("")
    lines.append("| latency | samples | p50 | p99 | p99.9 | max | ≥ 1 ms late (rate) |")
    lines.append("| --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    b = rep["baseline"]
    for k, s in b["threads"].items():
        lines.append(latency_row(f"baseline wake-up, thread on CPU {k[3:]}", s))
    lines.append(latency_row("baseline wake-up, both threads", b["combined"]))
    for case in ("loop", "loaded"):
        if case not in rep:
            continue
        c = rep[case]
        t = CASE_TITLES[case]
        lines.append(latency_row(f"{t}: plant wake-up", c["plant_wakeup"]))
        lines.append(latency_row(f"{t}: plant period", c["plant_period"]))
        lines.append(latency_row(f"{t}: round trip (on-time answers)", c["round_trip"]))
        lines.append(latency_row(f"{t}: controller compute", c["controller_compute"]))
    lines.append("")
    cases = [c for c in ("loop", "loaded") if c in rep]
    lines.append("| deadlines | " + " | ".join(CASE_TITLES[c] for c in cases) + " |")
    lines.append("| --- |" + " ---: |" * len(cases))

    def row(name, f):
        lines.append(f"| {name} | " + " | ".join(f(rep[c]) for c in cases) + " |")
    row("engaged ticks (on time + missed)", lambda c: str(c["engaged_ticks"]))
    row("deadline misses (rate)", lambda c: f"{c['deadline_misses']} ({pct(c['miss_rate'])})")
    row("95% interval of the miss rate (if ticks were independent)",
        lambda c: "–" if not c["miss_rate_95ci"] else
        f"{pct(c['miss_rate_95ci'][0])} – {pct(c['miss_rate_95ci'][1])}")
    row("… in a stall (the machine's)",
        lambda c: f"{c['misses_in_stall']} ({pct(c['misses_in_stall_rate'])})")
    row("… the loop's own", lambda c: f"{c['misses_own']} ({pct(c['misses_own_rate'])})")
    row("miss episodes (runs of consecutive misses; in a stall) / longest run",
        lambda c: f"{c['miss_episodes']} ({c['miss_episodes_in_stall']}) / "
                  f"{c['longest_miss_run']} ticks")
    row("late commands", lambda c: str(c["late_commands"]))
    row("skipped cycles", lambda c: str(c["skipped_cycles"]))
    row("holding ticks", lambda c: str(c["ticks_holding"]))
    row("watchdog trips", lambda c: str(c["watchdog_trips"]))
    row("miss rate ÷ baseline's ≥ 1 ms rate",
        lambda c: fmt_ratio(ratio(c["miss_rate"], b["combined"]["ge_1ms_rate"])))
    if "loaded" in rep and "loop" in rep:
        lines.append(f"| loaded ÷ unloaded miss rate | | "
                     f"{fmt_ratio(rep['ratios']['loaded_over_unloaded_miss_rate'])} |")
    if rep.get("loaded", {}).get("render"):
        r = rep["loaded"]["render"]
        lines.append(f"| render frames written / dropped | | {r['frames_written']} / "
                     f"{r['frames_dropped']} |")
    lines.append("")
    lines.append(f"Baseline ≥ 1 ms: {b['combined']['ge_1ms']} of {b['combined']['samples']} "
                 f"wake-ups ({pct(b['combined']['ge_1ms_rate'])}, 95% interval "
                 f"{' – '.join(pct(x) for x in b['combined']['ge_1ms_rate_95ci'] or [])}); ≥ 0.5 ms: "
                 f"{b['combined']['ge_half_period']} ({pct(b['combined']['ge_half_period_rate'])})"
                 f"; either CPU (sum of the threads' rates): {pct(b['either_cpu_ge_1ms_rate'])}.")
    lines.append("")
    lines.append("| target | measured | met |")
    lines.append("| --- | --- | --- |")
    for t in rep["targets"]:
        m = t["measured"]
        ms = "–" if m is None else (fmt_ratio(m) if t["unit"] == "x" else (f"{m:.1f} fps" if t["unit"] == "fps" else f"{fmt_us(m)} µs"))
        lines.append(f"| {t['target'].replace('<=', '≤').replace(' us', ' µs').replace(' x ', ' × ')} "
                     f"| {ms} ({t['detail'].replace(' us', ' µs')}) | {'yes' if t['met'] else 'no'} |")
    lines.append("")
    if len(rep["baseline"]["per_slice"]) > 1:
        lines.append("| slice | baseline ≥ 1 ms | " + " | ".join(
            f"{CASE_TITLES[c]} miss rate" for c in cases) + " | load average at start |")
        lines.append("| ---: | ---: |" + " ---: |" * len(cases) + " --- |")
        for i, bs in enumerate(rep["baseline"]["per_slice"]):
            load = rep["baseline"]["environment"]["loadavg_begin"][i]
            lines.append(f"| {i + 1} | {pct(bs['ge_1ms_rate'])} | " + " | ".join(
                pct(rep[c]["per_slice"][i]["miss_rate"]) for c in cases) + f" | {load} |")
        lines.append("")
    rt = []
    rt.append("baseline " + ("ok" if b["rt_effective"]["ok"] else "NOT as asked") + " ("
              + (b["rt_effective"]["probed"][0]["cyclictest"] or "not probed") + ")")
    for c in cases:
        pr = rep[c]["rt_effective"]["probed"][0]
        rt.append(f"{CASE_TITLES[c]} " + ("ok" if rep[c]["rt_effective"]["ok"] else "NOT as asked")
                  + f" (plant: {pr['plant_probed']}; controller: {pr['controller_probed']}"
                  + (f"; render: {pr['render_probed']}" if pr.get("render_probed") else "") + ")")
    env = []
    for c in ["baseline"] + cases:
        e = rep[c]["environment"]
        busy = ", ".join(f"CPU {k[3:]} {v:.0f}%" for k, v in e.get("cpu_busy_pct", {}).items())
        st = ", ".join(f"CPU {k[3:]} {v:.0f} ms" for k, v in e.get("steal_ms", {}).items())
        env.append(f"{CASE_TITLES[c]}: busy {busy or '?'}; steal {st or '?'}")
    lines.append("CPU time during each case (its own processes included) and the hypervisor's "
                 "steal time, over all slices: " + "; ".join(env) + ".")
    lines.append("")
    lines.append("Real-time settings that took effect (read from /proc half-way through each "
                 "case): " + "; ".join(rt) + ".")
    not_rt = sum(pr.get("plant_threads_not_rt", 0) + pr.get("controller_threads_not_rt", 0)
                 for c in cases for pr in rep[c]["rt_effective"]["probed"])
    if not_rt:
        lines.append("The plant's and the controller's other thread is LCM's UDP receive thread "
                     "(LCM 1.3's udpm provider starts it at the first subscribe, before the "
                     "processes switch to SCHED_FIFO): it stays SCHED_OTHER on all CPUs, so "
                     "every state and command passes through a normal-priority thread. "
                     "`scripts/jitter --rt-all-threads` measures what making it real-time is "
                     "worth.")
    lines.append("")
    lines.append(HOW_TO_READ)
    lines.append("")
    if not rep["checks"]["all_ok"]:
        lines.append("**Consistency checks failed:** " + ", ".join(rep["checks"]["failed"]))
        lines.append("")
    return "\n".join(lines)


HOW_TO_READ = """\
How to read it. The baseline is `cyclictest` with the loop's own settings (1 kHz, SCHED_FIFO 80,
one thread pinned to each of CPU 0 and CPU 1, mlockall, no PM-QoS tuning: `--default-system`):
its wake-up latency is what this machine does to a 1 kHz real-time thread that does no work,
and its rate of latencies ≥ 1 ms is the rate of periods in which such a thread would have missed
a 1 ms deadline. The loop's deadline-miss rate (misses ÷ engaged ticks, i.e. ticks on time or
missed, not holding) should be of the same order: what it adds is the loop's own cost (LCM over
UDP loopback, the network stack, the controller's tick). The plant's wake-up latency is the same
measurement as the baseline's thread on CPU 0, with the plant's work around it. A deadline miss
is attributed to *the machine* when the plant's own wake-up at that tick or the tick before was
more than half a period (500 µs) late — a vCPU stall that the baseline also sees as a > 500 µs
latency; the rest are *the loop's own*. The method sees only stalls of the plant's CPU: a stall
of the controller's CPU (1) or of the network path counts as the loop's own, so compare the
loop's own rate with the baseline thread on CPU 1 as well. Round trips are only the on-time
answers (the plant does not time late ones): they leave out exactly the answers that missed,
and a round trip beyond 1 ms is one the plant still saw in time because it was stalled itself.
Cases run interleaved, slice by slice, so that a noisy neighbour (load average, CPU busy and
steal time above) hurts all of them alike; the per-slice rows show how much the rates move,
and the 95% intervals assume independent ticks (misses cluster, so the real spread is wider)."""


# ---------------------------------------------------------------------------------------------
# Plots

def plot_all(root, hists, rep):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    def step(ax, h, label, style="-"):
        if not h:
            return
        # Every 1 µs bin [b, b+1) from the first to the last non-empty one, empty ones at 0
        # (drawn as drops to the bottom of the log axis); bin 0 is drawn from 0.5 µs.
        lo, hi = min(h), max(h)
        edges = [max(b, 0.5) for b in range(lo, hi + 2)]
        counts = [h.get(b, 0) for b in range(lo, hi + 1)]
        ax.stairs(counts, edges, linestyle=style, label=label, linewidth=0.8)

    def finish(ax, fig, title, name, marks=True):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_ylim(bottom=0.7)
        ax.set_xlabel("µs (1 µs bins)")
        ax.set_ylabel("count")
        ax.set_title(title)
        if marks:
            for x, lab in ((500, "½ period"), (1000, "1 period")):
                ax.axvline(x, color="grey", linewidth=0.6, linestyle=":")
                ax.text(x, ax.get_ylim()[1], lab, fontsize=7, ha="right", va="top",
                        rotation=90, color="grey")
        ax.legend(fontsize=8)
        ax.grid(True, which="major", linewidth=0.3)
        fig.tight_layout()
        path = os.path.join(root, name)
        fig.savefig(path, dpi=100)
        plt.close(fig)
        return path

    written = []
    base = hists["baseline"]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for cpu in sorted(base):
        step(ax, base[cpu], f"cyclictest thread on CPU {cpu[3:]}")
    written.append(finish(ax, fig, "baseline: wake-up latency, 1 kHz SCHED_FIFO 80",
                          "baseline_latency.png"))
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    step(ax, base.get("cpu0", {}), "baseline, CPU 0 (cyclictest)", ":")
    for case in ("loop", "loaded"):
        if case in hists:
            step(ax, hists[case]["wakeup"], f"plant, {CASE_TITLES[case]}")
    written.append(finish(ax, fig, "plant wake-up latency (CPU 0)", "plant_wakeup.png"))
    for key, name, title, marks in (("rtt", "round_trip.png", "state → command round trip "
                                     "(on-time answers)", True),
                                    ("compute", "compute.png", "controller tick compute time",
                                     False)):
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        for case in ("loop", "loaded"):
            if case in hists:
                step(ax, hists[case][key], CASE_TITLES[case])
        written.append(finish(ax, fig, title, name, marks))
    return [os.path.basename(p) for p in written]


# ---------------------------------------------------------------------------------------------

def build_report(root):
    suite = read_json(os.path.join(root, "suite.json"))
    prio = suite.get("rt_priority", 80)
    cpu_p, cpu_c = suite.get("cpu_plant", 0), suite.get("cpu_controller", 1)
    slices = slice_dirs(root)
    if not slices:
        raise InputError(f"{root} holds no slice*/ folders (run scripts/jitter first)")
    rep = {"suite": suite}
    hists = {}
    checks = []
    base_dirs = [os.path.join(s, "baseline") for s in slices]
    rep["baseline"], hists["baseline"], c = aggregate_baseline(base_dirs, prio, [cpu_p, cpu_c])
    checks += c
    for case in ("loop", "loaded"):
        dirs = [os.path.join(s, case) for s in slices]
        present = [os.path.isdir(d) for d in dirs]
        if not any(present):
            continue
        if not all(present):
            raise InputError(f"{root}: case {case} is missing in some slices")
        rep[case], hists[case], c = aggregate_loop(dirs, case, prio, cpu_p, cpu_c)
        checks += c
    base_rate = rep["baseline"]["combined"]["ge_1ms_rate"]
    rep["ratios"] = {
        "loop_miss_rate_over_baseline_ge_1ms_rate":
            ratio(rep["loop"]["miss_rate"], base_rate) if "loop" in rep else None,
        "loop_own_miss_rate_over_baseline_ge_1ms_rate":
            ratio(rep["loop"]["misses_own_rate"], base_rate) if "loop" in rep else None,
        "loaded_miss_rate_over_baseline_ge_1ms_rate":
            ratio(rep["loaded"]["miss_rate"], base_rate) if "loaded" in rep else None,
        "loaded_over_unloaded_miss_rate":
            ratio(rep["loaded"]["miss_rate"], rep["loop"]["miss_rate"])
            if "loaded" in rep and "loop" in rep else None,
    }
    rep["targets"] = evaluate_targets(rep)
    failed = []
    for c in checks:
        for k, v in c.items():
            if isinstance(v, bool) and not v:
                failed.append(f"{k} ({c['where']})")
    rep["checks"] = {"all_ok": not failed, "failed": failed, "details": checks}
    rep["method"] = {
        "percentile": "upper edge of the 1 µs bin holding the ceil(p*n)-th smallest sample "
                      "(exact rational rank), capped at the exact maximum",
        "ge_1ms": "samples in bins >= 1000 µs (latency >= 1 ms to the bin)",
        "miss_rate": "deadline_misses / (ticks_on_time + deadline_misses)",
        "stall_attribution": "a miss is the machine's when the plant's own wake-up at that tick "
                             "or the one before was > half a period late; the rest are the "
                             "loop's own",
    }
    return rep, hists


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dir", help="the scripts/jitter output folder")
    ap.add_argument("--no-plots", action="store_true", help="skip the PNGs")
    args = ap.parse_args(argv)
    try:
        if not os.path.isdir(args.dir):
            raise InputError(f"no folder {args.dir}")
        rep, hists = build_report(args.dir)
        rep["plots"] = [] if args.no_plots else plot_all(args.dir, hists, rep)
        with open(os.path.join(args.dir, "report.json"), "w") as f:
            json.dump(rep, f, indent=1, sort_keys=False)
            f.write("\n")
        md = markdown(rep)
        if rep["plots"]:
            md += "\n" + " ".join(f"![{p}]({p})" for p in rep["plots"]) + "\n"
        with open(os.path.join(args.dir, "report.md"), "w") as f:
            f.write(md)
    except InputError as e:
        print(f"jitter_report: {e}", file=sys.stderr)
        return 2
    # The tables (everything up to the reading guide) on stdout.
    print(md.split("How to read it.")[0].rstrip())
    print(f"\njitter_report: wrote {args.dir}/report.json, report.md"
          + (", " + ", ".join(rep["plots"]) if rep["plots"] else ""))
    if not rep["checks"]["all_ok"]:
        print("jitter_report: consistency checks failed: " + ", ".join(rep["checks"]["failed"]),
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
