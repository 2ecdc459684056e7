"""The suite's targets, each measured and met or not."""

from .aggregate import ratio
from .markdown import fmt_us, pct

TARGETS = {
    "miss_rate_over_baseline": 1.5,  # loop miss rate <= 1.5 x baseline's >= 1 ms rate
    "miss_rate_over_pingpong": 1.2,  # loop miss rate <= 1.2 x the ping-pong's (the structure's)
    "rtt_p50_us": 100.0,
    "compute_p999_us": 5.0,
    "render_adds": 0.10,  # loaded miss rate <= 1.1 x unloaded
    "render_fps": 25.0,  # live frames written per second (640x480, no MSAA, 30 asked)
}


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
        lp = rep.get("loop_over_pingpong")
        if lp is not None:
            pr = lp["pingpong_miss_rate"]
            if lp.get("pingpong_missed_nothing"):
                met = r == 0
                detail = (f"the ping-pong missed nothing (95% upper bound "
                          f"{pct((lp['pingpong_miss_rate_95ci'] or [None, None])[1])}); the loop {pct(r)}")
            else:
                met = r <= TARGETS["miss_rate_over_pingpong"] * pr
                detail = f"{pct(r)} vs {pct(pr)}"
            targets.append({"target": "loop deadline-miss rate <= 1.2 x the ping-pong's",
                            "measured": lp["ratio"], "unit": "x", "detail": detail,
                            "met": bool(met)})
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
