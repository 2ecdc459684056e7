#!/usr/bin/python3
"""The damping schedule of a run (any scenario), in two panels over time:
  1. sigma_hat (the estimate) and sigma (exact) of the smallest singular value, with epsilon
     (log scale; zeros drawn at 1e-16);
  2. the damping factor lambda (eq. 19) and the constraint weight w (eq. 20).
Intervals with sigma_hat < epsilon are shaded (epsilon from --scenario or --epsilon).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plotlib as pl  # noqa: E402

PROG = "plot_sigma_lambda_w.py"
NEEDS = ["t", "sigma_hat", "sigma", "lambda", "w"]


def main(argv=None):
    args = pl.parser(PROG, __doc__, epsilon=True).parse_args(argv)
    run = pl.load_csv(PROG, args.csv)
    pl.require(PROG, run, NEEDS)
    eps = pl.epsilon_of(PROG, args, required=False)
    np = pl.np
    t = run["t"]
    fig, (a1, a2) = pl.new_figure(2)
    pl.shade_singular(a1, run, eps)
    pl.shade_singular(a2, run, eps, label=False)
    a1.plot(t, pl.positive_for_log(run["sigma_hat"]), color=pl.C_SIGMA_HAT, lw=1.5,
            label=pl.sigma_symbol(run) + " (estimate)")
    a1.plot(t, pl.positive_for_log(run["sigma"]), color=pl.C_SIGMA, lw=1.0, ls="--",
            label=pl.sigma_symbol(run, exact=True) + " (exact)")
    if eps is not None:
        a1.axhline(eps, color=pl.C_EPS, ls="--", lw=1.0, label=r"$\epsilon$ = %g" % eps)
    a1.set_yscale("log")
    a1.set_ylabel("smallest singular value (log)")
    a1.legend(loc="best", fontsize=7.5, framealpha=0.9)
    pl.finish_time_axis(a1)
    a1.set_xlabel("")
    a2.plot(t, run["lambda"], color=pl.C_LAMBDA, lw=1.4,
            label=r"$\lambda$ (damping), max %.3g" % np.nanmax(run["lambda"]))
    a2.plot(t, run["w"], color=pl.C_W, lw=1.4,
            label="w (constraint weight), min %.3g" % np.nanmin(run["w"]))
    a2.set_ylim(-0.05, 1.1)
    a2.set_ylabel(r"$\lambda$, w")
    a2.legend(loc="best", fontsize=7.5, framealpha=0.9)
    pl.finish_time_axis(a2, t[0], t[-1])
    a1.set_title(args.title or "%s: %s, $\\lambda$ and w" % (pl.scenario_name(PROG, args, run),
                                                           pl.sigma_symbol(run)), fontsize=11)
    pl.save(PROG, fig, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
