"""The histogram PNGs (matplotlib, log-log steps of the 1 µs bins)."""

import os

from .markdown import CASE_TITLES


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
    if "pingpong" in hists:
        step(ax, hists["pingpong"]["wakeup"], "ping (ping-pong)", "--")
    for case in ("loop", "loaded"):
        if case in hists:
            step(ax, hists[case]["wakeup"], f"plant, {CASE_TITLES[case]}")
    written.append(finish(ax, fig, "plant wake-up latency (CPU 0)", "plant_wakeup.png"))
    for key, name, title, marks in (("rtt", "round_trip.png", "state → command round trip "
                                     "(on-time answers)", True),
                                    ("compute", "compute.png", "controller tick compute time",
                                     False)):
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        for case in ("pingpong", "loop", "loaded"):
            if case in hists and key in hists[case]:
                step(ax, hists[case][key], CASE_TITLES[case])
        written.append(finish(ax, fig, title, name, marks))
    return [os.path.basename(p) for p in written]
