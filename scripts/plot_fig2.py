#!/usr/bin/python3
"""Fig. 2 of the paper (§4.1): space plot of the planar arm's end point.

The actual end-point path (x_x, x_y) with the reference path (xd_x, xd_y), the reachable
circle (radius --reach, 2 m for the 1 m + 1 m arm), and a marker where the arm stretches out
(first sample with sigma_hat < epsilon). Equal axes.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plotlib as pl  # noqa: E402

PROG = "plot_fig2.py"
NEEDS = ["t", "xd_x", "x_x", "xd_y", "x_y", "sigma_hat"]


def main(argv=None):
    p = pl.parser(PROG, __doc__, epsilon=True)
    p.add_argument("--reach", type=float, default=2.0, metavar="R",
                   help="radius of the reachable circle in m (default 2)")
    args = p.parse_args(argv)
    run = pl.load_csv(PROG, args.csv)
    pl.require(PROG, run, NEEDS, "t, xd_x, x_x, xd_y, x_y, sigma_hat: a planar run")
    eps = pl.epsilon_of(PROG, args)
    np = pl.np

    t, x, y = run["t"], run["x_x"], run["x_y"]
    xd, yd = run["xd_x"], run["xd_y"]
    fig, (ax,) = pl.new_figure()
    th = np.linspace(0, 2 * np.pi, 721)
    ax.plot(args.reach * np.cos(th), args.reach * np.sin(th), ":", color="0.3", lw=1.2,
            label="reachable circle, r = %g m" % args.reach)
    ax.plot(xd, yd, "--", color="0.55", lw=1.8, label="reference path")
    ax.plot(x, y, "-", color="tab:blue", lw=2.0, label="end-point path")
    ax.plot(x[0], y[0], "o", color="tab:blue", ms=7, label="start (t = %.3g s)" % t[0])
    ax.plot(x[-1], y[-1], "s", color="tab:blue", ms=6, label="end (t = %.3g s)" % t[-1])
    ax.plot(xd[-1], yd[-1], "s", mfc="none", mec="0.4", ms=6,
            label="reference end")
    below = np.flatnonzero(run["sigma_hat"] < eps)
    if below.size:
        k = below[0]
        ax.plot(x[k], y[k], "*", color="tab:red", ms=15, zorder=5,
                label="stretched out (t = %.3f s):\nfirst %s < $\\epsilon$ = %g"
                % (t[k], pl.sigma_symbol(run), eps))
    # View: the data with a margin (the circle continues beyond it).
    xs = np.concatenate((x, xd))
    ys = np.concatenate((y, yd))
    xs, ys = xs[np.isfinite(xs)], ys[np.isfinite(ys)]
    span = max(xs.max() - xs.min(), ys.max() - ys.min(), 0.1)
    m = 0.15 * span
    ax.set_xlim(xs.min() - 4 * m, xs.max() + m)  # room for the legend
    ax.set_ylim(ys.min() - m, ys.max() + m)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel(r"$x_0$ (m)")
    ax.set_ylabel(r"$y_0$ (m)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower left", fontsize=8, framealpha=0.9)
    ax.set_title(args.title or "Fig. 2 - %s: end-point path" % pl.scenario_name(PROG, args, run))
    pl.save(PROG, fig, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
