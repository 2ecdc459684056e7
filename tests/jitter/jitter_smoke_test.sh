#!/usr/bin/env bash
# Smoke test of the timing-jitter suite: scripts/jitter --quick --duration 6 --slices 3 (three
# interleaved rounds of 2 s per case, about 35 s) runs end to end; report.json holds every
# figure, the ping-pong case (augtask-pingpong) and the loop's ratio to it; the counters add up
# (ticks = on time + missed + holding, every histogram's total equals its sample count, periods
# elapsed = ticks + skipped), for the loop's cases and the ping-pong's. Those are functional
# checks: they fail the test on any machine. One timing check, as a mechanism check: the loop's
# miss rate is at most 3x the baseline's >= 1 ms rate + 1%. It is judged against the suite's own
# cyclictest baseline (tests/processes/timing.py): skipped (exit 77, with the baseline) when that
# baseline had more than NOISE_THRESHOLD (1 %) of its wake-ups >= 1 ms late, a failure only on a
# quiet machine. Three interleaved slices of 2 s, not one of 1 s: the machine's stalls come in
# bursts (one 1 s slice measured 2.4% misses against a baseline 0.40% in the second before it,
# in CI on 2026-12-15; 3 x 1 s slices beside a build 0%, 1.8% and 3.2%), and more ticks,
# interleaved, spread a burst over the cases.
# usage: jitter_smoke_test.sh PORT   (the loop uses PORT, the loaded case PORT+1, the
#        ping-pong PORT+2)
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
sys.path.insert(0, os.path.join(os.environ["AUGTASK_SOURCE_DIR"], "tests", "processes"))
import jitter_report as jr
from timing import TimingChecks

rep = json.load(open(os.path.join(root, "report.json")))
errors = []
# Under ASan the processes cannot mlockall (terabytes of shadow memory): not required there.
sanitized = os.environ.get("AUGTASK_SANITIZE", "OFF") in ("ON", "1", "TRUE")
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
    check(sanitized or c.get("rt_effective", {}).get("ok") is True,
          f"{case}: rt settings did not take effect")
check(rep["baseline"]["rt_effective"]["ok"] is True, "baseline: rt settings did not take effect")
# The ping-pong: the loop's figures without the controller's, the ratio and the loop's parts.
pp = rep.get("pingpong", {})
check("pingpong" in rep, "pingpong")
for part in ("plant_wakeup", "plant_period", "round_trip"):
    for f in latency_keys:
        check(f in pp.get(part, {}), f"pingpong.{part}.{f}")
        check(pp.get(part, {}).get(f) is not None, f"pingpong.{part}.{f} is not null")
for f in loop_keys:
    check(f in pp, f"pingpong.{f}")
check(sanitized or pp.get("rt_effective", {}).get("ok") is True,
      "pingpong: rt settings did not take effect")
lp = rep.get("loop_over_pingpong", {})
for f in ("loop_miss_rate", "pingpong_miss_rate", "ratio", "round_trip_added_us", "plant_step",
          "controller_compute"):
    check(f in lp, f"loop_over_pingpong.{f}")
check((lp.get("ratio") is None) == (lp.get("pingpong_miss_rate") == 0),
      "loop_over_pingpong.ratio is undefined exactly when the ping-pong missed nothing")
check(lp.get("pingpong_miss_rate") != 0 or "ratio_lower_bound" in lp,
      "loop_over_pingpong: no ratio, and no bound instead")
for case in ("loop", "loaded"):
    for f in latency_keys:
        check((rep.get(case, {}).get("plant_step") or {}).get(f) is not None,
              f"{case}.plant_step.{f}")
noise = rep.get("machine_noise", {})
for f in ("baseline_ge_1ms_rate", "threshold", "noisy"):
    check(f in noise, f"machine_noise.{f}")
check(noise.get("threshold") == 0.01, "machine_noise.threshold is timing.py's NOISE_THRESHOLD")
check(rep.get("loaded", {}).get("render") is not None, "loaded.render")
for k in ("loop_miss_rate_over_baseline_ge_1ms_rate", "loaded_over_unloaded_miss_rate",
          "loop_miss_rate_over_pingpong_miss_rate", "pingpong_miss_rate_over_baseline_ge_1ms_rate"):
    check(k in rep["ratios"], f"ratios.{k}")
check(len(rep["targets"]) == 6, "six targets evaluated")
check(any(t["target"].startswith("loop deadline-miss rate <= 1.2 x the ping-pong") for t in rep["targets"]),
      "the loop-over-ping-pong target is evaluated")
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
    check(jr.hist_total(h.get("step", {})) == p["ticks"], f"{case}: step histogram total != ticks")
    check(p["ticks"] >= 1800, f"{case}: only {p['ticks']} ticks in a 2 s slice")
    check(p["ticks_on_time"] + p["deadline_misses"] >= 1600, f"{case}: the loop hardly engaged")
for sl in (1, 2, 3):
    d = os.path.join(root, f"slice{sl}", "pingpong")
    p = json.load(open(os.path.join(d, "ping.json")))
    q = json.load(open(os.path.join(d, "pong.json")))
    h = jr.read_hist_csv(os.path.join(d, "ping_hist.csv"))
    check(p["ticks"] == p["ticks_on_time"] + p["deadline_misses"] + p["ticks_holding"],
          f"pingpong: ticks != on time + missed + holding: {p}")
    check(jr.hist_total(h["wakeup"]) == p["ticks"], "pingpong: wake-up histogram total != ticks")
    check(jr.hist_total(h["period"]) == p["ticks"], "pingpong: period histogram total != ticks")
    check(jr.hist_total(h.get("rtt", {})) == p["rtt_samples"], "pingpong: rtt total != samples")
    check(p["ticks"] >= 1800, f"pingpong: only {p['ticks']} ticks in a 2 s slice")
    check(p["ticks_on_time"] + p["deadline_misses"] >= 1600, "pingpong: the ping hardly engaged")
    check(q["ticks"] >= p["ticks_on_time"], "pingpong: fewer answers sent than on time")
for case in ("loop", "loaded", "pingpong"):
    name = "ping.json" if case == "pingpong" else "plant.json"
    ps = [json.load(open(os.path.join(root, f"slice{n}", case, name))) for n in (1, 2, 3)]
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

if errors:
    print("FAIL:\n  " + "\n  ".join(errors), file=sys.stderr)
    sys.exit(1)
print("jitter_smoke: functional checks ok")

# The timing check, judged against the suite's own cyclictest baseline: the slices' histograms
# summed into one (cyclictest's --histfile format, as tests/processes/timing.py reads it).
hists = [os.path.join(root, f"slice{n}", "baseline", "cyclictest.hist") for n in (1, 2, 3)]
rows, footer = {}, {}
for path in hists:
    for line in open(path):
        if line.startswith("# Histogram Overflows:") or line.startswith("# Max Latencies:") \
                or line.startswith("# Total:") or line.startswith("# Min Latencies:"):
            key, vals = line.split(":", 1)
            vals = [int(x) for x in vals.split()]
            old = footer.get(key)
            op = max if key == "# Max Latencies" else min if key == "# Min Latencies" else \
                (lambda a, b: a + b)
            footer[key] = vals if old is None else [op(a, b) for a, b in zip(old, vals)]
        elif line[:1].isdigit():
            f = line.split()
            counts = [int(x) for x in f[1:]]
            prev = rows.get(int(f[0]))
            rows[int(f[0])] = counts if prev is None else [a + b for a, b in zip(prev, counts)]
merged = os.path.join(root, "baseline_merged.hist")
with open(merged, "w") as out:
    out.write("# Histogram\n")
    for us in sorted(rows):
        out.write(f"{us:06d} " + "\t".join(f"{n:06d}" for n in rows[us]) + "\n")
    for key in ("# Total", "# Min Latencies", "# Max Latencies", "# Histogram Overflows"):
        out.write(f"{key}: " + " ".join(f"{n:05d}" for n in footer.get(key, [])) + "\n")
timing = TimingChecks(merged, source="the suite's own cyclictest baseline, 3 slices")

base = rep["baseline"]["combined"]["ge_1ms_rate"]
rate = rep["loop"]["miss_rate"]
print(f"jitter_smoke: loop miss rate {100 * rate:.3f}% (stalls {rep['loop']['misses_in_stall']}, "
      f"own {rep['loop']['misses_own']}), ping-pong {100 * pp['miss_rate']:.3f}%, baseline "
      f">= 1 ms rate {100 * base:.3f}%, with render {100 * rep['loaded']['miss_rate']:.3f}%; "
      f"load average {rep['suite']['loadavg_begin']}")
if sanitized:
    # ASan + UBSan slow the tick ~10x: the mechanism ran and its counts add up, but a timing
    # bound would measure the sanitizers, not the loop.
    print("jitter_smoke: sanitizer build: miss-rate bound not checked")
else:
    timing.check(rate <= 3 * base + 0.01,
                 f"loop miss rate {100 * rate:.3f}% > 3 x baseline {100 * base:.3f}% + 1%")
timing.finish()
PY
