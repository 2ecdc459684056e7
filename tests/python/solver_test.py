#!/usr/bin/env python3
"""The Python module against the C++ tick: the same scenario run in a Python loop (q += dq)
and by augtask-offline (the in-process C++ run) agree to 1e-12 at every tick.

usage: solver_test.py BUILD_DIR SOURCE_DIR
"""
import csv
import math
import subprocess
import sys
import tempfile
import os

build, source = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(build, "python"))
import numpy as np  # noqa: E402
import augtask  # noqa: E402

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


# The puma7_artificial case study, written out by hand as a user of the module would.
chain = augtask.KinematicChain.from_urdf(os.path.join(source, "models/puma7.urdf"),
                                         "base_link", "ee_link")
n = chain.num_joints
check(n == 7, "puma7 has 7 joints")
task = augtask.AugmentedTask(["x", "y", "z", "rx", "ry", "rz"], ["q3"], n)
solver = augtask.Solver(chain, task, epsilon=0.03, lambda_max=0.03, w_min=0.1,
                        gain=[200.0] * 7, period=0.001)
rows = [{"type": "constant"}, {"type": "triangle", "amplitude": 0.3, "period": 2.0},
        {"type": "constant"}, {"type": "constant"}, {"type": "constant"}, {"type": "constant"},
        {"type": "constant", "start": 0.0}]
reference = augtask.Reference(rows)
q = np.array([0, -math.pi / 8, 0, -3 * math.pi / 8, 0, 0, 0], dtype=float)
reference.set_initial_values(solver.reset(q))

with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "ideal.csv")
    subprocess.run([os.path.join(build, "controller/augtask-offline"), "--scenario",
                    os.path.join(source, "scenarios/puma7_artificial.yaml"), "--csv", out,
                    "--quiet"], check=True)
    with open(out) as f:
        cpp = list(csv.DictReader(f))

worst = {"q": 0.0, "sigma_hat": 0.0, "lambda": 0.0, "w": 0.0}
damped = 0
for k, row in enumerate(cpp):
    xd, xdot = reference.sample(k * 0.001)
    r = solver.tick(q, xd, xdot)
    q_cpp = np.array([float(row[f"q{i + 1}"]) for i in range(n)])
    worst["q"] = max(worst["q"], float(np.max(np.abs(q - q_cpp))))
    worst["sigma_hat"] = max(worst["sigma_hat"], abs(r["sigma_hat"] - float(row["sigma_hat"])))
    worst["lambda"] = max(worst["lambda"], abs(r["lambda_"] - float(row["lambda"])))
    worst["w"] = max(worst["w"], abs(r["w"] - float(row["w"])))
    damped += r["lambda_"] > 0
    q = q + r["dq"]
print(f"{len(cpp)} ticks, {damped} damped; largest |python - C++|: " +
      ", ".join(f"{k} {v:.2e}" for k, v in worst.items()))
check(len(cpp) == 6000, "the C++ run has 6000 ticks")
check(damped > 0, "the run passes the singular region (lambda > 0 somewhere)")
for k, v in worst.items():
    check(v <= 1e-12, f"{k} agrees with the C++ tick to 1e-12 (got {v:.2e})")

# Your own Jacobian: schedule and eq. (12) straight from numpy.
lam, w = augtask.calc_schedule(0.0, 0.03, 0.03, 0.1)
check(abs(lam - 0.03) < 1e-15 and abs(w - 0.1) < 1e-15, "schedule at sigma 0 is (lambda_max, w_min)")
J = np.array([[1.0, 0.0], [0.0, 1e-9]])
wdls = augtask.WdlsSolver(2, 2)
dq, ok = wdls.solve(J, np.array([0.0, 1.0]), np.array([0.1, 0.1]), 0.03, 0.1)
expect = np.linalg.solve(J.T @ np.diag([1, 0.01]) @ J + 0.03**2 * np.eye(2),
                         J.T @ np.diag([1, 0.01]) @ np.array([0.1, 0.1]))
check(ok and np.allclose(dq, expect, rtol=0, atol=1e-15), "WdlsSolver.solve is eq. (12)")
est = augtask.SigmaEstimator(2, 2)
check(abs(est.reset(J) - 1e-9) < 1e-18, "SigmaEstimator.reset gives the exact sigma_min")
try:
    solver.tick(q[:3], xd, xdot)
    check(False, "a wrong-size q raises")
except ValueError as e:
    check("q: size 3, expected 7" in str(e), f"wrong-size q names the sizes ({e})")

print("solver_test: " + ("OK" if not failures else f"{len(failures)} checks FAILED"))
sys.exit(1 if failures else 0)
