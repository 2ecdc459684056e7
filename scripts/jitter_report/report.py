"""The whole report of one scripts/jitter output folder (report.json's content and the merged
histograms for the plots)."""

import os

import re

from .aggregate import aggregate_baseline, aggregate_loop, aggregate_pingpong, ratio
from .inputs import InputError, read_json, slice_dirs
from .targets import evaluate_targets

CASES = ("baseline", "pingpong", "loop", "loaded")


def noise_threshold():
    """The tests' threshold of a noisy machine (tests/processes/timing.py NOISE_THRESHOLD: a
    baseline with more of its wake-ups >= 1 ms late is too noisy to judge timing), read from
    that file so that there is one value; 0.01 if it cannot be read."""
    path = os.path.join(os.path.dirname(__file__), "..", "..", "tests", "processes", "timing.py")
    try:
        m = re.search(r"^NOISE_THRESHOLD = ([0-9.eE-]+)", open(path).read(), re.M)
        return float(m[1]) if m else 0.01
    except OSError:
        return 0.01


def loop_over_pingpong(loop, pp):
    """The loop's miss rate against the ping-pong's (the structure's own limit), and the parts
    of the difference the loop's histograms show: the plant's step (between the deadline and
    the next publish), the controller's compute, the round trip against the ping-pong's."""
    lr, pr = loop["miss_rate"], pp["miss_rate"]
    out = {"loop_miss_rate": lr, "pingpong_miss_rate": pr,
           "pingpong_miss_rate_95ci": pp["miss_rate_95ci"],
           "loop_miss_rate_95ci": loop["miss_rate_95ci"],
           "ratio": ratio(lr, pr)}
    if pr == 0:
        # Nothing to divide by: the ping-pong's rate is below its Wilson upper bound, so the
        # ratio is at least loop rate / that bound.
        hi = (pp["miss_rate_95ci"] or [None, None])[1]
        out["pingpong_missed_nothing"] = True
        out["ratio_lower_bound"] = ratio(lr, hi)
    rt_l, rt_p = loop["round_trip"], pp["round_trip"]
    out["round_trip_added_us"] = {
        q: (rt_l[q] - rt_p[q]) if rt_l[q] is not None and rt_p[q] is not None else None
        for q in ("p50_us", "p99_us", "p999_us", "max_us")}
    out["plant_step"] = loop.get("plant_step")
    out["controller_compute"] = loop["controller_compute"]
    return out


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
    for case in ("pingpong", "loop", "loaded"):
        dirs = [os.path.join(s, case) for s in slices]
        present = [os.path.isdir(d) for d in dirs]
        if not any(present):
            continue
        if not all(present):
            raise InputError(f"{root}: case {case} is missing in some slices")
        if case == "pingpong":
            rep[case], hists[case], c = aggregate_pingpong(dirs, prio, cpu_p, cpu_c)
        else:
            rep[case], hists[case], c = aggregate_loop(dirs, case, prio, cpu_p, cpu_c)
        checks += c
    base_rate = rep["baseline"]["combined"]["ge_1ms_rate"]
    threshold = noise_threshold()
    rep["machine_noise"] = {
        "baseline_ge_1ms_rate": base_rate,
        "baseline_ge_1ms_rate_95ci": rep["baseline"]["combined"]["ge_1ms_rate_95ci"],
        "threshold": threshold,
        "noisy": base_rate is not None and base_rate > threshold,
    }
    if "loop" in rep and "pingpong" in rep:
        rep["loop_over_pingpong"] = loop_over_pingpong(rep["loop"], rep["pingpong"])
    rep["ratios"] = {
        "loop_miss_rate_over_baseline_ge_1ms_rate":
            ratio(rep["loop"]["miss_rate"], base_rate) if "loop" in rep else None,
        "loop_own_miss_rate_over_baseline_ge_1ms_rate":
            ratio(rep["loop"]["misses_own_rate"], base_rate) if "loop" in rep else None,
        "loaded_miss_rate_over_baseline_ge_1ms_rate":
            ratio(rep["loaded"]["miss_rate"], base_rate) if "loaded" in rep else None,
        "loop_miss_rate_over_pingpong_miss_rate":
            rep["loop_over_pingpong"]["ratio"] if "loop_over_pingpong" in rep else None,
        "pingpong_miss_rate_over_baseline_ge_1ms_rate":
            ratio(rep["pingpong"]["miss_rate"], base_rate) if "pingpong" in rep else None,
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
        "pingpong": "augtask-pingpong: the pair's transport, messages, real-time set-up and "
                    "waiting with no MuJoCo and no solver (ping on the plant's CPU, pong on the "
                    "controller's); its miss rate is the structure's own limit",
        "stall_attribution": "a miss is the machine's when the plant's own wake-up at that tick "
                             "or the one before was > half a period late; the rest are the "
                             "loop's own",
    }
    return rep, hists
