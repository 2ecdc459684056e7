#!/usr/bin/python3
"""Fig. 7 of the paper (§4.2, kinematic singularity): the constraint variable q3 over time for a
run started at a kinematic singularity: the first 0.5 s (top panel) and the whole run (bottom
panel). Small angles are shown in mrad (or µrad). Intervals with sigma_hat < epsilon are
shaded when epsilon is known (--scenario or --epsilon) and the CSV has sigma_hat.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plotlib as pl  # noqa: E402

PROG = "plot_fig7.py"
NEEDS = ["t", "q3"]


def main(argv=None):
    p = pl.parser(PROG, __doc__, epsilon=True)
    p.add_argument("--first", type=float, default=0.5, metavar="S",
                   help="length of the first panel's window in s (default 0.5)")
    args = p.parse_args(argv)
    run = pl.load_csv(PROG, args.csv)
    pl.require(PROG, run, NEEDS)
    eps = pl.epsilon_of(PROG, args, required=False)
    np = pl.np
    t, q3 = run["t"], run["q3"]
    t_end = min(t[0] + args.first, t[-1])
    first = t <= t_end + 1e-12

    fig, axes = pl.new_figure(2, sharex=False)
    for ax, sel, label in ((axes[0], first, "first %g s" % args.first),
                           (axes[1], np.ones_like(first), "whole run")):
        f, unit = pl.angle_scale(q3[sel])
        pl.shade_singular(ax, run, eps, label=ax is axes[0])
        if "xd_q3" in run:
            ax.plot(t[sel], f * run["xd_q3"][sel], "--", color="0.5", lw=1.2,
                    label=r"reference $x_C$")
        ax.plot(t[sel], f * q3[sel], color="tab:blue", lw=1.6, label=r"$q_3$ (%s)" % label)
        k = int(np.nanargmax(np.abs(q3[sel])))
        ax.text(0.99, 0.04, r"max $|q_3|$ = %.3g %s at t = %.3f s"
                % (f * abs(q3[sel][k]), unit, t[sel][k]),
                transform=ax.transAxes, ha="right", va="bottom", fontsize=8,
                bbox=dict(fc="white", ec="0.8", alpha=0.9))
        ax.set_ylabel(r"$q_3$ (%s)" % unit)
        ax.legend(loc="upper right", fontsize=8, framealpha=0.9)
        pl.finish_time_axis(ax, t[sel][0], t[sel][-1])
    axes[0].set_title(args.title or "Fig. 7 - %s: $q_3$ from the kinematic singularity"
                      % pl.scenario_name(PROG, args, run), fontsize=11)
    pl.save(PROG, fig, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
