#!/usr/bin/python3
"""User-defined accuracy, measured (paper §3, eqs. 17-18): per tick, the damping error of
eq. (17) split into its end-effector part ‖e_E‖ and constraint part ‖e_C‖, predicted (lines)
and realised from the joints, δx − J δq (dots), for WDLS and for plain DLS (w = 1). While
damped, WDLS puts the error along the constraint rows; plain DLS spreads it.

usage: scripts/plot_accuracy.py --out FIG.png --name NAME WDLS_ANALYSIS.csv DLS_ANALYSIS.csv
(the CSVs written by augtask-report --analysis-csv)
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plotlib as pl  # noqa: E402

PROG = "plot_accuracy.py"
NEEDS = ["t", "predicted_e_E", "predicted_e_C", "realised_e_E", "realised_e_C", "damped"]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True)
    ap.add_argument("--name", default="")
    ap.add_argument("wdls")
    ap.add_argument("dls")
    a = ap.parse_args(argv)
    runs = []
    for label, path in (("WDLS", a.wdls), ("plain DLS (w = 1)", a.dls)):
        run = pl.load_csv(PROG, path)
        pl.require(PROG, run, NEEDS)
        runs.append((label, run))
    np = pl.np
    fig, axes = pl.new_figure(2, height=6.4)
    for ax, (label, run) in zip(axes, runs):
        t = run["t"]
        damped = run["damped"] > 0
        for a0, b0 in pl.intervals(t, damped):
            ax.axvspan(a0, b0, **pl.SHADE)
        for key, colour, text in (("e_E", "tab:blue", "end-effector part ‖e_E‖"),
                                  ("e_C", "tab:red", "constraint part ‖e_C‖")):
            pred = np.where(damped, run["predicted_" + key], np.nan)
            real = np.where(damped, run["realised_" + key], np.nan)
            ax.plot(t, pl.positive_for_log(pred), color=colour, lw=1.2,
                    label=text + ", eq. (17)")
            ax.plot(t[::5], pl.positive_for_log(real)[::5], ".", color=colour, ms=2,
                    label=text + ", realised δx − J δq")
        e = np.nansum(np.where(damped, run["realised_e_E"] ** 2, 0.0))
        c = np.nansum(np.where(damped, run["realised_e_C"] ** 2, 0.0))
        share = c / (e + c) if e + c > 0 else float("nan")
        ax.set_yscale("log")
        ax.set_ylabel("damping error (log)")
        ax.set_title("%s: share along x_C while damped = %.4f" % (label, share), fontsize=9)
        ax.legend(fontsize=6, loc="lower right", ncol=2)
        pl.finish_time_axis(ax)
    fig.suptitle("%s: where the damping error goes (shaded: damped, λ > 0)" % a.name, fontsize=10)
    pl.save(PROG, fig, a.out)
    print(a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
