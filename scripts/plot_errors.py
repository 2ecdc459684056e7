#!/usr/bin/python3
"""Errors of a run (any scenario), in three panels over time:
  1. end-effector position error e_pos (m), orientation error e_rot (rad; only when the run
     has orientation rows rx/ry/rz) and constraint error e_c, on a log scale (zeros drawn at
     1e-16);
  2. the constraint weight w (eq. 20; linear);
  3. the estimator error: |sigma_hat - sigma| on a log scale (abs, zeros drawn at 1e-16),
     drawn in one colour where sigma_hat >= sigma and another where sigma_hat < sigma.
Intervals with sigma_hat < epsilon are shaded when epsilon is known (--scenario/--epsilon).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plotlib as pl  # noqa: E402

PROG = "plot_errors.py"
NEEDS = ["t", "e_pos", "e_c", "w", "sigma_hat", "sigma"]


def main(argv=None):
    args = pl.parser(PROG, __doc__, epsilon=True).parse_args(argv)
    run = pl.load_csv(PROG, args.csv)
    orient = run.has_orientation_rows()
    needs = NEEDS + (["e_rot"] if orient else [])
    pl.require(PROG, run, needs)
    eps = pl.epsilon_of(PROG, args, required=False)
    np = pl.np
    t = run["t"]
    cu = pl.constraint_unit(PROG, args, run)

    fig, (a1, a2, a3) = pl.new_figure(3, height=7.2,
                                      gridspec_kw=dict(height_ratios=[2.2, 1, 1.4]))
    for ax in (a1, a2, a3):
        pl.shade_singular(ax, run, eps, label=ax is a2)

    def err(ax, name, color, label):
        y = run[name]
        ax.plot(t, pl.positive_for_log(y), color=color, lw=1.3,
                label="%s, max %.2g" % (label, np.nanmax(np.abs(y))))

    err(a1, "e_pos", "tab:blue", r"$e_{pos}$ EE position (m)")
    if orient:
        err(a1, "e_rot", "tab:orange", r"$e_{rot}$ EE orientation (rad)")
    err(a1, "e_c", "tab:green", r"$e_c$ constraint" + (" (%s)" % cu if cu else ""))
    a1.set_yscale("log")
    top = max(np.nanmax(np.abs(run["e_c"])), np.nanmax(np.abs(run["e_pos"])),
              pl.LOG_FLOOR)
    a1.set_ylim(pl.LOG_FLOOR / 5, top * 50)
    a1.set_ylabel("error norm (log; m, rad)")
    a1.legend(loc="upper right", fontsize=7.5, framealpha=0.9, ncol=1)
    pl.finish_time_axis(a1)
    a1.set_xlabel("")

    a2.plot(t, run["w"], color=pl.C_W, lw=1.4, label="w (constraint weight), min %.3g"
            % np.nanmin(run["w"]))
    a2.set_ylim(-0.05, 1.1)
    a2.set_ylabel("w")
    a2.legend(loc="lower right", fontsize=7.5, framealpha=0.9)
    pl.finish_time_axis(a2)
    a2.set_xlabel("")

    dev = run["sigma_hat"] - run["sigma"]
    mag = pl.positive_for_log(dev)
    over = np.where(dev >= 0, mag, np.nan)
    under = np.where(dev < 0, mag, np.nan)
    a3.plot(t, over, color="tab:brown", lw=1.1,
            label=r"$\hat\sigma \geq \sigma$ (%d samples)" % np.count_nonzero(dev >= 0))
    a3.plot(t, under, color="tab:cyan", lw=1.1,
            label=r"$\hat\sigma < \sigma$ (%d samples)" % np.count_nonzero(dev < 0))
    a3.set_yscale("log")
    dmax = max(np.nanmax(mag), pl.LOG_FLOOR)
    a3.set_ylim(pl.LOG_FLOOR / 5, dmax * 1e3)
    a3.set_ylabel(r"$|\hat\sigma - \sigma|$ (log)")
    a3.text(0.01, 0.93, r"estimator error, max $|\hat\sigma - \sigma|$ = %.2g" % dmax,
            transform=a3.transAxes, ha="left", va="top", fontsize=8,
            bbox=dict(fc="white", ec="0.8", alpha=0.9))
    a3.legend(loc="upper right", fontsize=7.5, framealpha=0.9)
    pl.finish_time_axis(a3, t[0], t[-1])
    a1.set_title(args.title or "%s: task errors, weight w, estimator error"
                 % pl.scenario_name(PROG, args, run), fontsize=11)
    pl.save(PROG, fig, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
