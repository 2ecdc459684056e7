"""report.md: the tables, the targets, the per-slice rows and the reading guide."""

from .aggregate import ratio

CASE_TITLES = {"baseline": "baseline (cyclictest)", "pingpong": "ping-pong", "loop": "loop",
               "loaded": "loop + render"}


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
    if "pingpong" in rep:
        c = rep["pingpong"]
        lines.append(latency_row("ping-pong: ping wake-up", c["plant_wakeup"]))
        lines.append(latency_row("ping-pong: ping period", c["plant_period"]))
        lines.append(latency_row("ping-pong: round trip (on-time answers)", c["round_trip"]))
    for case in ("loop", "loaded"):
        if case not in rep:
            continue
        c = rep[case]
        t = CASE_TITLES[case]
        lines.append(latency_row(f"{t}: plant wake-up", c["plant_wakeup"]))
        lines.append(latency_row(f"{t}: plant period", c["plant_period"]))
        lines.append(latency_row(f"{t}: round trip (on-time answers)", c["round_trip"]))
        if c.get("plant_step"):
            lines.append(latency_row(f"{t}: plant step (apply + MuJoCo)", c["plant_step"]))
        lines.append(latency_row(f"{t}: controller compute", c["controller_compute"]))
    lines.append("")
    cases = [c for c in ("pingpong", "loop", "loaded") if c in rep]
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
    if "pingpong" in rep:
        row("miss rate ÷ ping-pong's", lambda c: fmt_ratio(ratio(c["miss_rate"],
                                                               rep["pingpong"]["miss_rate"])))
    # The loaded case's column: one empty cell per case before it.
    lead = "| " * (cases.index("loaded") + 1) if "loaded" in cases else "| "
    if "loaded" in rep and "loop" in rep:
        lines.append(f"| loaded ÷ unloaded miss rate {lead}"
                     f"{fmt_ratio(rep['ratios']['loaded_over_unloaded_miss_rate'])} |")
    if rep.get("loaded", {}).get("render"):
        r = rep["loaded"]["render"]
        lines.append(f"| render frames written / dropped {lead}{r['frames_written']} / "
                     f"{r['frames_dropped']} |")
    lines.append("")
    if "loop_over_pingpong" in rep:
        lines += pingpong_gap(rep["loop_over_pingpong"])
    noise = rep.get("machine_noise")
    if noise:
        lines.append(f"Machine noise: cyclictest's ≥ 1 ms rate {pct(noise['baseline_ge_1ms_rate'])} "
                     f"against the tests' threshold {pct(noise['threshold'])} "
                     f"(tests/processes/timing.py NOISE_THRESHOLD): "
                     + ("**noisy** — timing checks on this run would be skipped."
                        if noise["noisy"] else "quiet enough to judge timing."))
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
    if "pingpong" in rep:
        pr = rep["pingpong"]["rt_effective"]["probed"][0]
        rt.append("ping-pong " + ("ok" if rep["pingpong"]["rt_effective"]["ok"]
                                  else "NOT as asked")
                  + f" (ping: {pr['ping_probed']}; pong: {pr['pong_probed']})")
    rt.append("baseline " + ("ok" if b["rt_effective"]["ok"] else "NOT as asked") + " ("
              + (b["rt_effective"]["probed"][0]["cyclictest"] or "not probed") + ")")
    for c in [c for c in cases if c != "pingpong"]:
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
                 for c in cases if c != "pingpong" for pr in rep[c]["rt_effective"]["probed"])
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


def pingpong_gap(lp):
    """The loop against the ping-pong: the ratio of their miss rates and the parts of the
    difference the loop's histograms show."""
    lines = []
    if lp.get("pingpong_missed_nothing"):
        hi = (lp["pingpong_miss_rate_95ci"] or [None, None])[1]
        head = (f"Loop ÷ ping-pong miss rate: the ping-pong missed nothing (95% upper bound "
                f"{pct(hi)}), so there is no ratio; the loop missed {pct(lp['loop_miss_rate'])}"
                + (f", at least {fmt_ratio(lp['ratio_lower_bound'])} the ping-pong's bound."
                   if lp.get("ratio_lower_bound") is not None else "."))
    else:
        ci = lp["pingpong_miss_rate_95ci"] or []
        head = (f"Loop ÷ ping-pong miss rate: **{fmt_ratio(lp['ratio'])}** "
                f"({pct(lp['loop_miss_rate'])} vs {pct(lp['pingpong_miss_rate'])}; the "
                f"ping-pong's 95% interval {' – '.join(pct(x) for x in ci)}).")
    lines.append(head + " What the loop adds to the structure, from its own histograms (µs):")
    lines.append("")
    lines.append("| part | p50 | p99 | p99.9 | max |")
    lines.append("| --- | ---: | ---: | ---: | ---: |")
    qs = ("p50_us", "p99_us", "p999_us", "max_us")
    if lp.get("plant_step"):
        s = lp["plant_step"]
        lines.append("| plant step before the next publish (apply + MuJoCo) | "
                     + " | ".join(fmt_us(s[q]) for q in qs) + " |")
    c = lp["controller_compute"]
    lines.append("| controller compute (its tick) | " + " | ".join(fmt_us(c[q]) for q in qs)
                 + " |")
    a = lp["round_trip_added_us"]
    lines.append("| round trip, loop − ping-pong | "
                 + " | ".join("–" if a[q] is None else f"{a[q]:+.0f}" for q in qs) + " |")
    lines.append("")
    return lines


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
The ping-pong (`augtask-pingpong`) is the loop's structure with none of its work: the same
LCM transport, messages, real-time set-up and waiting, ping on the plant's CPU and pong on the
controller's, no MuJoCo and no solver; its miss rate is what this machine does to the pair's
structure, so loop ÷ ping-pong is the part of the loop's misses that is the loop's work.
Cases run interleaved, slice by slice, so that a noisy neighbour (load average, CPU busy and
steal time above) hurts all of them alike; the per-slice rows show how much the rates move,
and the 95% intervals assume independent ticks (misses cluster, so the real spread is wider)."""
