#!/usr/bin/env bash
# Smoke test of the timing-jitter suite: scripts/jitter --quick --duration 6 --slices 3 (three
# interleaved rounds of 2 s per case, about 25 s) runs end to end; report.json holds every
# figure; the counters add up (ticks = on time + missed + holding, every histogram's total equals
# its sample count, periods elapsed = ticks + skipped); and, as a mechanism check, the loop's miss
# rate is at most 3x the baseline's >= 1 ms rate + 1%. Three interleaved slices of 2 s, not one
# of 1 s: the machine's stalls come in bursts (one 1 s slice measured 2.4% misses against a
# baseline 0.40% in the second before it, in CI on 2026-12-15; 3 x 1 s slices beside a build
# 0%, 1.8% and 3.2%), and more ticks, interleaved, spread a burst over the cases.
# usage: jitter_smoke_test.sh PORT   (the loop uses PORT, the loaded case PORT+1)
set -euo pipefail
SRC=${AUGTASK_SOURCE_DIR:?}
BUILD=${AUGTASK_BUILD:?}
export AUGTASK_BUILD=$BUILD
PY=/usr/bin/python3
port=${1:?usage: jitter_smoke_test.sh PORT}
work=$(mktemp -d /tmp/augtask-jitter.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

command -v cyclictest >/dev/null || { echo "SKIP: cyclictest (rt-tests) is not installed"; exit 77; }
[ "$(id -u)" -eq 0 ] || { echo "SKIP: needs root for SCHED_FIFO and mlockall"; exit 77; }

start=$(date +%s.%N)
"$SRC/scripts/jitter" --quick --duration 6 --slices 3 --out "$work/jitter" --lcm-port "$port" || fail "scripts/jitter failed"
wall=$(echo "$(date +%s.%N) - $start" | bc)
echo "jitter_smoke: suite took ${wall} s"

$PY - "$work/jitter" <<'PY'
import json, os, sys
root = sys.argv[1]
sys.path.insert(0, os.path.join(os.environ["AUGTASK_SOURCE_DIR"], "scripts"))
import jitter_report as jr

rep = json.load(open(os.path.join(root, "report.json")))
errors = []
def check(ok, what):
    if not ok:
        errors.append(what)

# Every figure is there.
latency_keys = ("samples", "p50_us", "p99_us", "p999_us", "max_us", "ge_1ms", "ge_1ms_rate")
for k in ("cpu0", "cpu1"):
    for f in latency_keys:
        check(f in rep["baseline"]["threads"].get(k, {}), f"baseline.threads.{k}.{f}")
for f in latency_keys:
    check(f in rep["baseline"]["combined"], f"baseline.combined.{f}")
loop_keys = ("ticks", "ticks_on_time", "ticks_holding", "engaged_ticks", "deadline_misses",
             "miss_rate", "misses_in_stall", "misses_in_stall_rate", "misses_own",
             "misses_own_rate", "skipped_cycles", "watchdog_trips", "late_commands",
             "rt_effective", "environment", "per_slice", "miss_episodes",
             "miss_episodes_in_stall", "longest_miss_run")
for case in ("loop", "loaded"):
    check(case in rep, case)
    c = rep.get(case, {})
    for part in ("plant_wakeup", "plant_period", "round_trip", "controller_compute"):
        for f in latency_keys:
            check(f in c.get(part, {}), f"{case}.{part}.{f}")
            check(c.get(part, {}).get(f) is not None, f"{case}.{part}.{f} is not null")
    for f in loop_keys:
        check(f in c, f"{case}.{f}")
    # Under ASan the processes cannot mlockall (terabytes of shadow memory): not required there.
    sanitized = os.environ.get("AUGTASK_SANITIZE", "OFF") in ("ON", "1", "TRUE")
    check(sanitized or c.get("rt_effective", {}).get("ok") is True,
          f"{case}: rt settings did not take effect")
check(rep["baseline"]["rt_effective"]["ok"] is True, "baseline: rt settings did not take effect")
check(rep.get("loaded", {}).get("render") is not None, "loaded.render")
for k in ("loop_miss_rate_over_baseline_ge_1ms_rate", "loaded_over_unloaded_miss_rate"):
    check(k in rep["ratios"], f"ratios.{k}")
check(len(rep["targets"]) == 5, "five targets evaluated")
check(any(t["target"].startswith("live render >= 25 fps") for t in rep["targets"]),
      "the live render's fps target is evaluated")
check(rep["checks"]["all_ok"], "report consistency checks: " + ", ".join(rep["checks"]["failed"]))
for png in ("baseline_latency.png", "plant_wakeup.png", "round_trip.png", "compute.png"):
    check(os.path.getsize(os.path.join(root, png)) > 1000, png)
for name in ("report.md",):
    check("| target |" in open(os.path.join(root, name)).read(), f"{name} has the targets table")

# Counts add up, recomputed here from the raw files of the slice.
for case, sl in [(c, n) for c in ("loop", "loaded") for n in (1, 2, 3)]:
    d = os.path.join(root, f"slice{sl}", case)
    p = json.load(open(os.path.join(d, "plant.json")))
    ctl = json.load(open(os.path.join(d, "controller.json")))
    h = jr.read_hist_csv(os.path.join(d, "plant_hist.csv"))
    ch = jr.read_hist_csv(os.path.join(d, "controller_hist.csv"))
    check(p["ticks"] == p["ticks_on_time"] + p["deadline_misses"] + p["ticks_holding"],
          f"{case}: ticks != on time + missed + holding: {p}")
    check(jr.hist_total(h["wakeup"]) == p["ticks"], f"{case}: wake-up histogram total != ticks")
    check(jr.hist_total(h["period"]) == p["ticks"], f"{case}: period histogram total != ticks")
    check(jr.hist_total(h.get("rtt", {})) == p["rtt_samples"], f"{case}: rtt total != samples")
    check(jr.hist_total(ch["compute"]) == ctl["ticks"], f"{case}: compute total != ticks")
    check(p["ticks"] >= 1800, f"{case}: only {p['ticks']} ticks in a 2 s slice")
    check(p["ticks_on_time"] + p["deadline_misses"] >= 1600, f"{case}: the loop hardly engaged")
for case in ("loop", "loaded"):
    ps = [json.load(open(os.path.join(root, f"slice{n}", case, "plant.json"))) for n in (1, 2, 3)]
    r = rep[case]
    check(r["engaged_ticks"] == sum(p["ticks_on_time"] + p["deadline_misses"] for p in ps),
          f"{case}: engaged")
    check(r["plant_wakeup"]["samples"] == sum(p["ticks"] for p in ps),
          f"{case}: report wake-up samples")
    check(r["misses_in_stall"] + r["misses_own"] == r["deadline_misses"], f"{case}: attribution")
    check(r["periods_elapsed"] == sum(p["ticks"] + p["skipped_cycles"] for p in ps),
          f"{case}: periods elapsed")
    check(r["miss_episodes"] == sum(p["miss_episodes"] for p in ps), f"{case}: miss episodes")
    check(len(r["per_slice"]) == 3, f"{case}: three slices")
for k in ("cpu0", "cpu1"):
    t = rep["baseline"]["threads"][k]
    check(t["samples"] == t["cycles"], f"baseline {k}: histogram total != cycles")
    check(t["samples"] >= 5400, f"baseline {k}: only {t['samples']} cycles in 3 x 2 s")

# Mechanism check: the loop misses no more often than the machine stalls, within reason.
base = rep["baseline"]["combined"]["ge_1ms_rate"]
rate = rep["loop"]["miss_rate"]
print(f"jitter_smoke: loop miss rate {100 * rate:.3f}% (stalls {rep['loop']['misses_in_stall']}, "
      f"own {rep['loop']['misses_own']}), baseline >= 1 ms rate {100 * base:.3f}%, "
      f"with render {100 * rep['loaded']['miss_rate']:.3f}%; load average "
      f"{rep['suite']['loadavg_begin']}")
if os.environ.get("AUGTASK_SANITIZE", "OFF") in ("ON", "1", "TRUE"):
    # ASan + UBSan slow the tick ~10x: the mechanism ran and its counts add up, but a timing
    # bound would measure the sanitizers, not the loop.
    print("jitter_smoke: sanitizer build: miss-rate bound not checked")
else:
    check(rate <= 3 * base + 0.01,
          f"loop miss rate {100 * rate:.3f}% > 3 x baseline {100 * base:.3f}% + 1%")
if errors:
    print("FAIL:\n  " + "\n  ".join(errors), file=sys.stderr)
    sys.exit(1)
print("jitter_smoke: ok")
PY
