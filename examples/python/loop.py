#!/usr/bin/env python3
"""The augtask solver in your own Python loop: your URDF, your task, numpy in and out.

The tool of a three-joint planar arm follows a 5 cm circle (x, y); its angle is the constraint.
usage: loop.py [URDF]   (PYTHONPATH must hold the augtask module: build/python)
"""
import math
import os
import sys

import numpy as np
import augtask

here = os.path.dirname(os.path.abspath(__file__))
urdf = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "own_robot.urdf")
chain = augtask.KinematicChain.from_urdf(urdf, "base", "tool")
task = augtask.AugmentedTask(["x", "y"], ["rz"], chain.num_joints)
solver = augtask.Solver(chain, task, epsilon=0.05, lambda_max=0.05, w_min=0.1,
                        gain=[200.0, 200.0, 20.0], period=0.001)
q = np.array([0.3, 1.2, 0.8])
x0 = solver.reset(q)
worst = 0.0
for k in range(2000):
    a = 2 * math.pi * k * 0.001
    xd = x0 + [0.05 * (math.cos(a) - 1), 0.05 * math.sin(a), 0.0]
    xdot = np.array([-0.05 * 2 * math.pi * math.sin(a), 0.05 * 2 * math.pi * math.cos(a), 0.0])
    r = solver.tick(q, xd, xdot)
    if k > 100:
        worst = max(worst, math.hypot(r["error"][0], r["error"][1]))
    q = q + r["dq"]  # your robot: send q + dq to its joint position interface
print(f"python loop: 2000 ticks, largest tool position error after 0.1 s {worst:.3g} m, "
      f"sigma-hat {r['sigma_hat']:.3f}, lambda {r['lambda_']:.3f}, w {r['w']:.3f}")
sys.exit(0 if worst < 1e-3 else 1)
