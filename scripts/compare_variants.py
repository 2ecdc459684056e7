#!/usr/bin/python3
"""Compares the solver variants of one case study (scripts/demo's ablation runs): writes a
Markdown table (peak and RMS end-effector position/orientation error, peak constraint error,
peak joint speed, time damped, failed (held) ticks, cost per tick) and an overlay figure of the
variants' errors and joint speeds.

usage: scripts/compare_variants.py --name NAME --table OUT.md --figure OUT.png \\
           LABEL=RUN_DIR [LABEL=RUN_DIR ...]
Each RUN_DIR holds run.csv (scripts/run) and controller_summary.json.
"""
import argparse
import csv
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plotlib as pl  # noqa: E402

PROG = "compare_variants.py"


def load(prog, run_dir):
    path = os.path.join(run_dir, "run.csv")
    if not os.path.exists(path):
        pl.fail(prog, "no %s" % path)
    rows = list(csv.DictReader(open(path)))
    if not rows:
        pl.fail(prog, "%s has no rows" % path)
    qcols = [c for c in rows[0] if c.startswith("q") and c[1:].isdigit()]
    col = lambda c: [float(r[c]) for r in rows]
    t = col("t")
    dt = t[1] - t[0] if len(t) > 1 else 0.001
    q = [[float(r[c]) for c in qcols] for r in rows]
    speed = [max(abs(a - b) for a, b in zip(q[k + 1], q[k])) / dt for k in range(len(q) - 1)]
    speed.append(0.0)
    summary = {}
    sp = os.path.join(run_dir, "controller_summary.json")
    if os.path.exists(sp):
        summary = json.load(open(sp))
    return {"t": t, "e_pos": col("e_pos"), "e_rot": col("e_rot"), "e_c": col("e_c"),
            "lambda": col("lambda"), "status": col("status"), "speed": speed, "dt": dt,
            "summary": summary}


def peak_at(t, v):
    k = max(range(len(v)), key=lambda i: v[i])
    return v[k], t[k]


def rms(v):
    return math.sqrt(sum(x * x for x in v) / len(v))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--name", required=True)
    ap.add_argument("--table", required=True)
    ap.add_argument("--figure", required=True)
    ap.add_argument("runs", nargs="+", metavar="LABEL=RUN_DIR")
    a = ap.parse_args(argv)
    runs = []
    for item in a.runs:
        if "=" not in item:
            pl.fail(PROG, "expected LABEL=RUN_DIR, got %s" % item)
        label, d = item.rsplit("=", 1)
        runs.append((label, load(PROG, d)))
    has_rot = any(max(r["e_rot"]) > 0 for _, r in runs)
    head = ["variant", "peak ‖e_p‖ (m)", "RMS ‖e_p‖ (m)"]
    if has_rot:
        head += ["peak ‖e_o‖ (rad)", "RMS ‖e_o‖ (rad)"]
    head += ["peak ‖e_C‖", "peak joint speed (rad/s)", "time damped (s)", "failed (held) ticks",
             "cost per tick p50 / p99 (µs)"]
    lines = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    for label, r in runs:
        t = r["t"]
        pp, tp = peak_at(t, r["e_pos"])
        cells = [label, "%.3g at %.3f s" % (pp, tp), "%.3g" % rms(r["e_pos"])]
        if has_rot:
            pr, tr = peak_at(t, r["e_rot"])
            cells += ["%.3g at %.3f s" % (pr, tr), "%.3g" % rms(r["e_rot"])]
        failed = [k for k, s in enumerate(r["status"]) if s < 0]
        s = r["summary"]
        cost = ("%.2f / %.2f" % (s["compute_p50_ns"] / 1e3, s["compute_p99_ns"] / 1e3)
                if "compute_p50_ns" in s else "-")
        cells += ["%.3g" % max(r["e_c"]), "%.3g" % max(r["speed"]),
                  "%.3f" % (sum(1 for x in r["lambda"] if x > 0) * r["dt"]),
                  ("%d, first at t = %.3f s" % (len(failed), t[failed[0]])) if failed else "0",
                  cost]
        lines.append("| " + " | ".join(cells) + " |")
    with open(a.table, "w") as f:
        f.write("\n".join(lines) + "\n")

    plt = pl.pyplot()
    fig, axes = plt.subplots(3, 1, figsize=(9, 8.5), sharex=True)
    for label, r in runs:
        axes[0].plot(r["t"], pl.positive_for_log(pl.np.array(r["e_pos"])), lw=1.1, label=label)
        axes[1].plot(r["t"], pl.positive_for_log(pl.np.array(r["e_c"])), lw=1.1, label=label)
        axes[2].plot(r["t"], r["speed"], lw=1.0, label=label)
    axes[0].set_ylabel("‖e_p‖ (m, log)")
    axes[1].set_ylabel("‖e_C‖ (log)")
    axes[2].set_ylabel("max |δq|/δt (rad/s)")
    for ax in axes[:2]:
        ax.set_yscale("log")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="upper right", ncol=3)
    axes[2].set_xlabel("t (s)")
    axes[0].set_title("%s: solver variants (lockstep processes; held ticks move nothing)" % a.name,
                      fontsize=10)
    fig.tight_layout()
    fig.savefig(a.figure, dpi=90)
    print(a.table)
    print(a.figure)
    return 0


if __name__ == "__main__":
    sys.exit(main())
