#!/usr/bin/python3
"""The path in the task plane (any scenario): the actual x against the desired x_d in the plane
of two task rows, by default the two end-effector position rows (x, y, z) whose desired values
span the most (the plane of a circle or a figure-eight), else the first two task rows.
--rows A,B picks them. Start and end are marked; the largest distance |x - x_d| is given.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plotlib as pl  # noqa: E402

PROG = "plot_task_path.py"


def main(argv=None):
    p = pl.parser(PROG, __doc__)
    p.add_argument("--rows", metavar="A,B", help="the two task rows of the plane (e.g. x,z)")
    args = p.parse_args(argv)
    run = pl.load_csv(PROG, args.csv)
    np = pl.np
    rows = run.task_rows()
    if args.rows:
        pick = [r.strip() for r in args.rows.split(",")]
        if len(pick) != 2 or any(r not in rows for r in pick):
            pl.fail(PROG, "--rows %s: give two of the run's task rows (%s)"
                    % (args.rows, ", ".join(rows)))
    else:
        cart = [r for r in rows if r in ("x", "y", "z")]
        if len(cart) >= 2:
            span = {r: np.nanmax(run["xd_" + r]) - np.nanmin(run["xd_" + r]) for r in cart}
            pick = sorted(cart, key=lambda r: (-span[r], cart.index(r)))[:2]
            pick.sort(key=cart.index)
        elif len(rows) >= 2:
            pick = rows[:2]
        else:
            pl.fail(PROG, "%s has %d task row(s): a plane needs two" % (run.path, len(rows)))
    a, b = pick
    xa, xb = run["x_" + a], run["x_" + b]
    da, db = run["xd_" + a], run["xd_" + b]
    unit = "m" if a in ("x", "y", "z") and b in ("x", "y", "z") else ""
    scale, shown = (1e3, "mm") if unit == "m" else (1.0, unit)
    dist = np.hypot(xa - da, xb - db)
    fig, (ax,) = pl.new_figure(1)
    ax.plot(da * scale, db * scale, color="0.6", lw=2.5, label="desired $x_d$")
    ax.plot(xa * scale, xb * scale, color="tab:blue", lw=1.0,
            label="actual x (max |x - x_d| in the plane %.2g %s)" % (dist.max(), unit))
    ax.plot(xa[0] * scale, xb[0] * scale, "o", color="tab:green", label="start")
    ax.plot(xa[-1] * scale, xb[-1] * scale, "s", color="tab:red", label="end")
    ax.set_xlabel("%s (%s)" % (a, shown) if shown else a)
    ax.set_ylabel("%s (%s)" % (b, shown) if shown else b)
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=7.5, framealpha=0.9)
    ax.set_title(args.title or "%s: path in the %s-%s plane" % (
        pl.scenario_name(PROG, args, run), a, b), fontsize=11)
    pl.save(PROG, fig, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
