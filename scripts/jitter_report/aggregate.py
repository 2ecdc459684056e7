"""Sums the slices of one case (baseline: cyclictest; loop and loaded: plant and controller) into
the report's figures, with the consistency checks of every slice."""

import math
import os

from .histogram import (LAST_BIN, PERIOD_US, count_at_least, hist_total, merge_hists,
                        percentile, stats)
from .inputs import InputError, read_cyclictest, read_hist_csv, read_json, read_render_log
from .probes import describe_probe, read_probe, rt_probe_ok, self_reported_rt, threads_not_rt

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


def ticker_checks(d, p, wake, period, rtt):
    """The consistency checks of one slice of a loop that publishes a state and waits for its
    answer until the next tick (the plant; the ping-pong's ping): its counters add up and every
    histogram holds exactly its samples."""
    ticks, skipped = p["ticks"], p["skipped_cycles"]
    period_sum_low = sum(b * n for b, n in period.items())  # lower edges: <= true sum
    # A period past the last bin (a stall of 100 ms or more) is counted at its lower edge: the
    # longest is known exactly (period_max_ns), so one such period is restored; with more, the
    # sum's lower bound is unknown and only its upper bound is checked.
    clipped = period.get(LAST_BIN, 0)
    if clipped:
        period_sum_low += max(0.0, p["period_max_ns"] / 1000.0 - LAST_BIN)
    expected_us = (ticks + skipped) * PERIOD_US
    last_wake_us = p["wakeup_max_ns"] / 1000.0
    return {
        "where": d,
        "ticks_equal_on_time_plus_misses_plus_holding":
            ticks == p["ticks_on_time"] + p["deadline_misses"] + p["ticks_holding"],
        "wakeup_histogram_total_equals_ticks": hist_total(wake) == ticks,
        "period_histogram_total_equals_ticks": hist_total(period) == ticks,
        "rtt_histogram_total_equals_rtt_samples": hist_total(rtt) == p["rtt_samples"],
        # Sum of periods = last wake-up - start = (ticks + skipped) periods + the last wake-up's
        # latency; binning loses < 1 µs per period.
        "periods_elapsed_equal_ticks_plus_skipped":
            period_sum_low <= expected_us + last_wake_us + 1
            and (clipped > 1 or period_sum_low + ticks >= expected_us),
        "misses_in_stall_at_most_misses":
            0 <= p["deadline_misses_in_stall"] <= p["deadline_misses"],
        "miss_episodes_add_up":
            0 <= p["miss_episodes_in_stall"] <= p["miss_episodes"] <= p["deadline_misses"]
            and (p["longest_miss_run"] > 0) == (p["deadline_misses"] > 0)
            and p["longest_miss_run"] * max(p["miss_episodes"], 1) >= p["deadline_misses"],
        # The process's own percentiles, recomputed from its CSV (C++ double rank).
        "plant_percentiles_match_csv": single_run_matches(p, wake, period),
    }


def ticker_figures(runs, h_wake, h_period, h_rtt, per_slice_extra=None):
    """The deadline figures of one case summed over its slices: wake-ups, periods, round
    trips, ticks on time and missed (in a stall or the loop's own), episodes."""
    def total(key):
        return sum(x[key] for x in runs)
    ticks = total("ticks")
    on_time = total("ticks_on_time")
    misses = total("deadline_misses")
    in_stall = total("deadline_misses_in_stall")
    engaged = on_time + misses
    rate = (lambda k: k / engaged if engaged else None)
    per_slice = []
    for p in runs:
        e = p["ticks_on_time"] + p["deadline_misses"]
        per_slice.append({"engaged_ticks": e, "deadline_misses": p["deadline_misses"],
                          "miss_rate": p["deadline_misses"] / e if e else None})
    return {
        "plant_wakeup": stats(merge_hists(h_wake), max(x["wakeup_max_ns"] for x in runs) / 1e3),
        "plant_period": stats(merge_hists(h_period), max(x["period_max_ns"] for x in runs) / 1e3,
                              period=True),
        # The plant keeps the round trip's maximum only to the µs (rtt_max_us, truncated): its
        # max here is the upper edge of its bin, like every other round-trip figure.
        "round_trip": stats(merge_hists(h_rtt), None),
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
        "longest_miss_run": max(x["longest_miss_run"] for x in runs),
        "skipped_cycles": total("skipped_cycles"),
        "periods_elapsed": ticks + total("skipped_cycles"),
        "late_commands": total("late_commands"),
        "rejected_commands": total("rejected_commands"),
        "watchdog_trips": total("watchdog_trips"),
        "rtt_samples": total("rtt_samples"),
        "per_slice": per_slice,
    }


def aggregate_loop(dirs, case, prio, cpu_plant, cpu_controller):
    plants, controllers, envs = [], [], []
    h_wake, h_period, h_rtt, h_compute, h_step = [], [], [], [], []
    checks, probes, renders = [], [], []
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
        checks.append(ticker_checks(d, p, wake, period, rtt) | {
            "compute_histogram_total_equals_controller_ticks":
                hist_total(compute) == c["ticks"],
            "controller_percentiles_match_csv": (
                round((percentile(compute, 0.5, c["compute_max_ns"] / 1e3, False) or 0) * 1e3)
                == c["compute_p50_ns"]
                and round((percentile(compute, 0.99, c["compute_max_ns"] / 1e3, False) or 0)
                          * 1e3) == c["compute_p99_ns"]
                and round((percentile(compute, 0.999, c["compute_max_ns"] / 1e3, False) or 0)
                          * 1e3) == c["compute_p999_ns"]),
        })
        if "step" in ph:  # plants since the step histogram (not in older runs)
            h_step.append(ph["step"])
            checks[-1]["step_histogram_total_equals_ticks"] = \
                hist_total(ph["step"]) == p["ticks"]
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
        if case == "loaded":
            renders.append(read_render_log(os.path.join(d, "render.log")))

    out = ticker_figures(plants, h_wake, h_period, h_rtt)
    out |= {
        "controller_compute": stats(merge_hists(h_compute),
                                    max(x["compute_max_ns"] for x in controllers) / 1e3),
        # The plant's Step() (applying the command, stepping MuJoCo): between the deadline and
        # the next state's publish. Absent from runs before the plant recorded it.
        "plant_step": stats(merge_hists(h_step), max(x.get("step_max_ns", 0) for x in plants)
                            / 1e3) if len(h_step) == len(dirs) else None,
        "controller_ticks": sum(x["ticks"] for x in controllers),
        "rt_effective": {"probed": probes, "ok": all(x["ok"] for x in probes)},
        "environment": env_summary(envs),
    }
    if case == "loaded":
        valid = [r for r in renders if r]
        out["render"] = {k: sum(r[k] for r in valid) for k in
                         ("frames_written", "frames_dropped", "frame_slots")} if valid else None
    hists = {"wakeup": merge_hists(h_wake), "period": merge_hists(h_period),
             "rtt": merge_hists(h_rtt), "compute": merge_hists(h_compute),
             "step": merge_hists(h_step)}
    return out, hists, checks


REQUIRED_PONG = ("ticks", "states_received", "mlock_ok", "fifo_ok", "affinity_ok", "rt_setup")


def aggregate_pingpong(dirs, prio, cpu_ping, cpu_pong):
    """The ping-pong case (augtask-pingpong: the pair's structure without its work): the ping's
    summary and histograms are a plant's (ping.json, ping_hist.csv), the pong's its own."""
    pings, envs, checks, probes = [], [], [], []
    h_wake, h_period, h_rtt = [], [], []
    pong_ticks = 0
    for d in dirs:
        p = read_json(os.path.join(d, "ping.json"))
        need_keys(p, REQUIRED_PLANT, f"{d}/ping.json")
        q = read_json(os.path.join(d, "pong.json"))
        need_keys(q, REQUIRED_PONG, f"{d}/pong.json")
        h = read_hist_csv(os.path.join(d, "ping_hist.csv"))
        wake, period, rtt = h.get("wakeup", {}), h.get("period", {}), h.get("rtt", {})
        pings.append(p)
        h_wake.append(wake)
        h_period.append(period)
        h_rtt.append(rtt)
        pong_ticks += q["ticks"]
        envs.append(read_json(os.path.join(d, "env.json")))
        checks.append(ticker_checks(d, p, wake, period, rtt) | {
            # Every on-time answer was sent by the pong; it answers only states it received.
            "pong_answers_at_least_on_time_ticks": q["ticks"] >= p["ticks_on_time"],
            "pong_answers_at_most_states_received": q["ticks"] <= q["states_received"],
        })
        rows = read_probe(os.path.join(d, "probe.txt"))
        probes.append({
            "slice": d,
            "ping_self_reported": p["rt_setup"],
            "ping_probed": describe_probe(rows, "ping"),
            "pong_self_reported": q["rt_setup"],
            "pong_probed": describe_probe(rows, "pong"),
            "ok": bool(p["mlock_ok"] and p["fifo_ok"] and p["affinity_ok"]
                       and q["mlock_ok"] and q["fifo_ok"] and q["affinity_ok"]
                       and rt_probe_ok(rows, "ping", [cpu_ping], prio, True)
                       and rt_probe_ok(rows, "pong", [cpu_pong], prio, True)),
        })
    out = ticker_figures(pings, h_wake, h_period, h_rtt)
    out |= {
        "pong_ticks": pong_ticks,
        "rt_effective": {"probed": probes, "ok": all(x["ok"] for x in probes)},
        "environment": env_summary(envs),
    }
    hists = {"wakeup": merge_hists(h_wake), "period": merge_hists(h_period),
             "rtt": merge_hists(h_rtt)}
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
