#!/usr/bin/python3
"""Fig. 5 of the paper (§4.2, artificial singularity): the constraint variable q3 over time
(top panel), with the wrist angles q5 and q7 that rotate by +-pi/2 to compensate it (bottom
panel, +-pi/2 guide lines). Intervals with sigma_hat < epsilon are shaded when epsilon is
known (--scenario or --epsilon) and the CSV has sigma_hat.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plotlib as pl  # noqa: E402

PROG = "plot_fig5.py"
NEEDS = ["t", "q3", "q5", "q7"]


def main(argv=None):
    args = pl.parser(PROG, __doc__, epsilon=True).parse_args(argv)
    run = pl.load_csv(PROG, args.csv)
    pl.require(PROG, run, NEEDS, "t, q3, q5, q7: a seven-joint run")
    eps = pl.epsilon_of(PROG, args, required=False)
    np = pl.np
    t = run["t"]

    fig, (a1, a2) = pl.new_figure(2)
    pl.shade_singular(a1, run, eps)
    pl.shade_singular(a2, run, eps, label=False)
    if "xd_q3" in run:
        a1.plot(t, run["xd_q3"], "--", color="0.5", lw=1.2, label=r"reference $x_C$")
    q3 = run["q3"]
    a1.plot(t, q3, color="tab:blue", lw=1.8, label=r"$q_3$ (constraint)")
    k = int(np.nanargmax(np.abs(q3)))
    a1.annotate("%+.3f rad at t = %.2f s" % (q3[k], t[k]), (t[k], q3[k]),
                xytext=(20, 12 if q3[k] < 0 else -12), textcoords="offset points", fontsize=8,
                va="center", arrowprops=dict(arrowstyle="->", lw=0.8))
    lo, hi = np.nanmin(q3), np.nanmax(q3)
    pad = 0.08 * max(hi - lo, 1e-9)
    a1.set_ylim(lo - pad, hi + pad)
    a1.set_ylabel(r"$q_3$ (rad)")
    a1.legend(loc="best", fontsize=8, framealpha=0.9)
    pl.finish_time_axis(a1)
    a1.set_xlabel("")

    for v, txt in ((np.pi / 2, r"$+\pi/2$"), (-np.pi / 2, r"$-\pi/2$")):
        a2.axhline(v, color="0.45", ls=":", lw=1.1)
        a2.text(t[-1], v, " " + txt, va="center", ha="left", fontsize=9, color="0.3")
    a2.axhline(0, color="0.75", lw=0.8)
    a2.plot(t, run["q5"], color="tab:green", lw=1.8, label=r"$q_5$")
    a2.plot(t, run["q7"], color="tab:purple", lw=1.8, label=r"$q_7$")
    a2.set_ylabel(r"$q_5$, $q_7$ (rad)")
    a2.set_ylim(-2.0, 2.0)
    a2.set_yticks([-np.pi / 2, -np.pi / 4, 0, np.pi / 4, np.pi / 2])
    a2.set_yticklabels(["-1.57", "-0.79", "0", "0.79", "1.57"])
    a2.legend(loc="center right", fontsize=8, framealpha=0.9)
    pl.finish_time_axis(a2, t[0], t[-1])
    a1.set_title(args.title or "Fig. 5 - %s: $q_3$, with wrist $q_5$, $q_7$"
                 % pl.scenario_name(PROG, args, run), fontsize=11)
    pl.save(PROG, fig, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
