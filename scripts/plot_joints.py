#!/usr/bin/python3
"""Joints of a run (any scenario) against their limits, in two panels over time:
  1. every joint's position within its URDF range, (q - lower) / (upper - lower): 0 is the lower
     limit, 1 the upper (continuous joints, which have none, are left out);
  2. every joint's speed |q_k+1 - q_k| / dt as a share of its velocity limit (the scenario's
     plant.velocity_limit, else the URDF's), with the scenario's bounds.max_joint_speed as a
     share of the tightest limit when set.
The limits come from --scenario (augtask-scenario --json), which this figure needs.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plotlib as pl  # noqa: E402

PROG = "plot_joints.py"


def main(argv=None):
    args = pl.parser(PROG, __doc__).parse_args(argv)
    run = pl.load_csv(PROG, args.csv)
    if not args.scenario:
        pl.fail(PROG, "needs --scenario YAML (the joint limits)")
    sc = pl.load_scenario(PROG, args.scenario)
    joints = sc.data["robot"]["joints"]
    pl.require(PROG, run, ["t"] + ["q%d" % (i + 1) for i in range(len(joints))])
    np = pl.np
    t = run["t"]
    fig, (a1, a2) = pl.new_figure(2, height=6.4)
    a1.axhspan(0.0, 1.0, color="0.93", lw=0)
    worst = 0.0
    for i, j in enumerate(joints):
        q = run["q%d" % (i + 1)]
        if j["lower"] is None or j["upper"] is None or j["upper"] <= j["lower"]:
            continue
        share = (q - j["lower"]) / (j["upper"] - j["lower"])
        a1.plot(t, share, lw=1.2, label="q%d %s" % (i + 1, j["name"]))
    a1.axhline(0.0, color="k", lw=0.8, ls="--")
    a1.axhline(1.0, color="k", lw=0.8, ls="--")
    a1.set_ylim(-0.05, 1.05)
    a1.set_ylabel("position in range (0 lower, 1 upper)")
    a1.legend(loc="upper right", fontsize=6.5, ncol=2, framealpha=0.9)
    pl.finish_time_axis(a1)
    a1.set_xlabel("")
    tightest = None
    if len(t) > 1:
        dt = np.diff(t)
        dt[dt <= 0] = np.nan
        for i, j in enumerate(joints):
            limit = j["velocity_limit"] or j["velocity"]
            if not limit:
                continue
            tightest = limit if tightest is None else min(tightest, limit)
            speed = np.abs(np.diff(run["q%d" % (i + 1)])) / dt / limit
            worst = max(worst, np.nanmax(speed))
            a2.plot(t[:-1], speed, lw=1.0, label="q%d" % (i + 1))
    a2.axhline(1.0, color="k", lw=0.8, ls="--", label="velocity limit")
    bound = sc.data.get("bounds", {}).get("max_joint_speed")
    if bound is not None and tightest:
        a2.axhline(bound / tightest, color="tab:red", lw=1.0, ls=":",
                   label="bounds.max_joint_speed %g (of the tightest)" % bound)
    a2.set_ylim(0, max(1.1, worst * 1.1))
    a2.set_ylabel("|joint speed| / its limit")
    a2.legend(loc="upper right", fontsize=6.5, ncol=2, framealpha=0.9)
    pl.finish_time_axis(a2, t[0], t[-1])
    a1.set_title(args.title or "%s: joints against their limits (max speed %.2g of its limit)"
                 % (pl.scenario_name(PROG, args, run), worst), fontsize=10)
    pl.save(PROG, fig, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
