#!/usr/bin/python3
"""Fig. 8 of the paper (§4.2, kinematic singularity): the exact smallest singular value sigma_7
of the augmented Jacobian, its estimate sigma_hat_7 and the damping factor lambda over the
first 0.5 s (--first) of a run started at a kinematic singularity, with the epsilon line.
Top panel: linear scale (all three); bottom panel: the estimator's deviation
|sigma_hat - sigma| on a log scale (exact zeros drawn at 1e-16).
With --analysis (augtask-report --analysis-csv), a first panel shows ALL singular values of J
(sigma_1..sigma_n) and the one whose left singular vector lies most along x_C: the paper's text
has the wrist/shoulder value rise and the constraint's value become the smallest.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plotlib as pl  # noqa: E402

PROG = "plot_fig8.py"
NEEDS = ["t", "sigma", "sigma_hat", "lambda"]


def main(argv=None):
    p = pl.parser(PROG, __doc__, epsilon=True)
    p.add_argument("--first", type=float, default=0.5, metavar="S",
                   help="length of the time window in s (default 0.5)")
    p.add_argument("--analysis", metavar="CSV",
                   help="per-tick analysis CSV (all singular values): adds the first panel")
    args = p.parse_args(argv)
    run = pl.load_csv(PROG, args.csv)
    pl.require(PROG, run, NEEDS)
    eps = pl.epsilon_of(PROG, args)
    np = pl.np
    t = run["t"]
    sel = t <= min(t[0] + args.first, t[-1]) + 1e-12
    ts = t[sel]
    s, sh, lam = run["sigma"][sel], run["sigma_hat"][sel], run["lambda"][sel]
    S, SH = pl.sigma_symbol(run, exact=True), pl.sigma_symbol(run)

    if args.analysis:
        an = pl.load_csv(PROG, args.analysis)
        names = sorted((c for c in an.names if c.startswith("sigma") and c[5:].isdigit()),
                       key=lambda c: int(c[5:]))
        pl.require(PROG, an, ["t", "sigma_constraint"] + names)
        fig, (a0, a1, a2) = pl.new_figure(3, height=8.4)
        sa = an["t"] <= min(an["t"][0] + args.first, an["t"][-1]) + 1e-12
        for i, c in enumerate(names):
            a0.plot(an["t"][sa], an[c][sa], lw=1.0 if i < len(names) - 2 else 2.0,
                    label=r"$\sigma_{%s}$" % c[5:])
        a0.plot(an["t"][sa], an["sigma_constraint"][sa], "k:", lw=1.6,
                label=r"$\sigma$ of $x_C$ (its $u$ lies most along $x_C$)")
        gap = an[names[-2]][sa] - an[names[-1]][sa]
        crossed = gap.min() < 1e-3
        a0.text(0.01, 0.03, ("%s and %s meet at t = %.3f s" if crossed else
                             "no crossing: min(%s - %s) = %.3g") %
                ((r"$\sigma_{%s}$" % names[-2][5:], r"$\sigma_{%s}$" % names[-1][5:],
                  an["t"][sa][gap.argmin()]) if crossed else
                 (r"$\sigma_{%s}$" % names[-2][5:], r"$\sigma_{%s}$" % names[-1][5:], gap.min())),
                transform=a0.transAxes, fontsize=8, bbox=dict(fc="white", ec="0.8", alpha=0.9))
        a0.set_ylabel("singular values of J")
        a0.legend(loc="upper right", fontsize=7, ncol=3, framealpha=0.9)
        pl.finish_time_axis(a0)
        a0.set_xlabel("")
    else:
        fig, (a1, a2) = pl.new_figure(2)
    for ax in (a1, a2):
        for a, b in pl.intervals(ts, sh < eps):
            ax.axvspan(a, b, label=(r"$\hat\sigma < \epsilon$ (damped)" if ax is a1 else None),
                       **pl.SHADE)
    a1.axhline(eps, color=pl.C_EPS, ls="--", lw=1.1, label=r"$\epsilon$ = %g" % eps)
    a1.plot(ts, s, color=pl.C_SIGMA, lw=2.4, alpha=0.8, label=S + " (exact SVD)")
    a1.plot(ts, sh, color=pl.C_SIGMA_HAT, lw=1.3, ls="--", label=SH + " (estimate)")
    a1.plot(ts, lam, color=pl.C_LAMBDA, lw=1.6, label=r"$\lambda$ (damping)")
    a1.set_ylim(bottom=-0.004)
    a1.set_ylabel(r"$\sigma$, $\lambda$")
    a1.legend(loc="upper left", fontsize=8, framealpha=0.9, ncol=2)
    pl.finish_time_axis(a1)
    a1.set_xlabel("")
    dev = sh - s
    a2.plot(ts, pl.positive_for_log(dev), color="tab:brown", lw=1.3,
            label=r"$|\hat\sigma - \sigma|$ (zeros drawn at %g)" % pl.LOG_FLOOR)
    a2.set_yscale("log")
    a2.set_ylabel(r"$|$%s $-$ %s$|$ (log)" % (SH, S))
    k = np.flatnonzero(sh >= eps)
    exit_txt = ("%s reaches $\\epsilon$ at t = %.3f s" % (SH, ts[k[0]])) if k.size else \
        "%s stays below $\\epsilon$" % SH
    dmax = np.nanmax(np.abs(dev))
    a2.set_ylim(pl.LOG_FLOOR / 10, max(dmax, pl.LOG_FLOOR) * 1e4)
    a2.text(0.99, 0.95, exit_txt + r";  max $|\hat\sigma - \sigma|$ = %.2g" % dmax,
            transform=a2.transAxes, ha="right", va="top", fontsize=8,
            bbox=dict(fc="white", ec="0.8", alpha=0.9))
    a2.legend(loc="center right", fontsize=8, framealpha=0.9)
    pl.finish_time_axis(a2, ts[0], ts[-1])
    (a0 if args.analysis else a1).set_title(args.title or "Fig. 8 - %s: %s, %s and $\\lambda$, first %g s"
                 % (pl.scenario_name(PROG, args, run), S, SH, args.first), fontsize=11)
    pl.save(PROG, fig, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
