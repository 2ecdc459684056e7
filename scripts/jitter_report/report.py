"""The whole report of one scripts/jitter output folder (report.json's content and the merged
histograms for the plots)."""

import os

from .aggregate import aggregate_baseline, aggregate_loop, ratio
from .inputs import InputError, read_json, slice_dirs
from .targets import evaluate_targets

CASES = ("baseline", "loop", "loaded")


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
