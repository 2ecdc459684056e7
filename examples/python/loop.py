#!/usr/bin/env python3
"""The augtask solver in your own Python loop: your URDF, your task, numpy in and out.

Two ways in:
  loop.py [--urdf URDF --base LINK --tip LINK --rows x,y --constraint rz]
      a chain and rows of your own; the tool's first two rows follow a 5 cm circle, the rest are
      held (default: the bundled three-joint planar arm, examples/own_robot.urdf)
  loop.py --scenario FILE.yaml
      everything a scenario's task says (docs/scenario.md): its rows (on other links too), its
      references, gains and start, through augtask.ScenarioSolver
Exit 0 when the tracked rows stay within 1 mm (1 mrad) after the first 0.1 s, 1 when not, 2 on a
bad argument or file (with a message). The module: `pip install .`, or PYTHONPATH=build/python.
"""
import argparse
import math
import os
import sys

import numpy as np
import augtask

here = os.path.dirname(os.path.abspath(__file__))


def run_scenario(path, seconds):
    solver = augtask.ScenarioSolver(path)
    q = np.array(solver.initial_q)
    solver.reset(q)
    ticks = int(round((seconds or solver.duration) / solver.period))
    worst = 0.0
    for k in range(ticks):
        r = solver.tick(q, k * solver.period)
        if k * solver.period > 0.1:
            worst = max(worst, float(np.max(np.abs(r["error"]))))
        q = q + r["dq"]  # your robot: send q + dq to its joint position interface
    print(f"python loop: {solver.name}, {ticks} ticks, {solver.num_joints} joints, "
          f"{solver.num_rows} rows: largest row error after 0.1 s {worst:.3g}, "
          f"sigma-hat {r['sigma_hat']:.3f}, lambda {r['lambda_']:.3f}, w {r['w']:.3f}")
    return worst


def run_chain(a, seconds):
    chain = augtask.KinematicChain.from_urdf(a.urdf, a.base, a.tip)
    rows = [r for r in a.rows.split(",") if r]
    constraint = [r for r in a.constraint.split(",") if r]
    task = augtask.AugmentedTask(rows, constraint, chain.num_joints)
    solver = augtask.Solver(chain, task, epsilon=0.05, lambda_max=0.05, w_min=0.1,
                            gain=[200.0] * len(rows) + [20.0] * len(constraint), period=0.001)
    q = np.array([float(v) for v in a.q.split(",")]) if a.q else np.full(chain.num_joints, 0.3)
    if q.size != chain.num_joints:
        raise ValueError(f"--q has {q.size} values; the chain {a.base} -> {a.tip} has "
                         f"{chain.num_joints} joints")
    x0 = solver.reset(q)
    ticks = int(round(seconds / 0.001))
    worst = 0.0
    for k in range(ticks):
        phase = 2 * math.pi * k * 0.001
        xd = x0.copy()
        xdot = np.zeros_like(x0)
        # The first two rows on a 5 cm circle (one turn a second), every other row held.
        xd[0] += 0.05 * (math.cos(phase) - 1)
        xdot[0] = -0.05 * 2 * math.pi * math.sin(phase)
        if len(x0) > 1:
            xd[1] += 0.05 * math.sin(phase)
            xdot[1] = 0.05 * 2 * math.pi * math.cos(phase)
        r = solver.tick(q, xd, xdot)
        if k > 100:
            worst = max(worst, float(np.max(np.abs(r["error"][:len(rows)]))))
        q = q + r["dq"]  # your robot: send q + dq to its joint position interface
    print(f"python loop: {ticks} ticks, {chain.num_joints} joints: largest tool row error after "
          f"0.1 s {worst:.3g}, sigma-hat {r['sigma_hat']:.3f}, lambda {r['lambda_']:.3f}, "
          f"w {r['w']:.3f}")
    return worst


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n\n", 1)[1])
    ap.add_argument("--scenario", help="a scenario file: its chain, task, references and start")
    ap.add_argument("--urdf", default=os.path.join(here, "..", "own_robot.urdf"))
    ap.add_argument("--base", default="base", help="base link of the chain")
    ap.add_argument("--tip", default="tool", help="tip link (the end effector)")
    ap.add_argument("--rows", default="x,y", help="end-effector rows: x y z rx ry rz")
    ap.add_argument("--constraint", default="rz", help="constraint rows (q1.., x.., LINK.z ...)")
    ap.add_argument("--q", help="start q, comma-separated (default 0.3 rad each)")
    ap.add_argument("--seconds", type=float, help="run length (default: the scenario's, or 2 s)")
    a = ap.parse_args()
    try:
        worst = run_scenario(a.scenario, a.seconds) if a.scenario else run_chain(a, a.seconds or 2.0)
    except (RuntimeError, ValueError) as e:
        print(f"loop.py: error: {e}", file=sys.stderr)
        return 2
    return 0 if worst < 1e-3 else 1


if __name__ == "__main__":
    sys.exit(main())
