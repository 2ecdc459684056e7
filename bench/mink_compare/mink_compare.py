#!/usr/bin/env python3
"""augtask against mink (a differential-IK QP on MuJoCo) on the same arm, task and velocity
limits, from one run: the Franka Panda (example-robot-data's URDF, its maker's position and
velocity limits), the tool's x along a line out (4 s) and back (4 s), its orientation and q3
held, (a) to 99.9 % of the reach along that line (through a near-singular, stretched pose) and
(b) 0.1 m beyond reach and back. Prints per-step time and tracking error side by side.

usage: bench/mink_compare/mink_compare.py [--build build] [--no-install]

mink runs in its own virtual environment, .deps/mink-1.3.0 (mink 1.3.0 from PyPI with the
MuJoCo it pins, made on the first run). When it cannot be made (no network, no wheel for this
machine) the script says so and exits 77 (skipped). augtask runs through the build's Python
module (build/python, augtask.ScenarioSolver: the scenario's limits, as the controller's).
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
MINK_VERSION = "1.3.0"
VENV = os.path.join(SOURCE, ".deps", "mink-" + MINK_VERSION)
SKIP = 77
URDF = os.path.join(SOURCE, ".deps/robots/share/example-robot-data/robots/panda_description/"
                    "urdf/panda.urdf")
ARM_JOINTS = [f"panda_joint{i}" for i in range(1, 8)]
TIP = "panda_hand_tcp"


def in_venv():
    """Re-runs this script under the venv's Python, making the venv first if needed."""
    python = os.path.join(VENV, "bin", "python")
    if os.path.realpath(sys.prefix) == os.path.realpath(VENV):
        return
    if not os.path.exists(python):
        if "--no-install" in sys.argv:
            print(f"SKIP: no {VENV} and --no-install")
            sys.exit(SKIP)
        print(f"mink_compare: making {VENV} (mink=={MINK_VERSION} from PyPI)", file=sys.stderr)
        ok = subprocess.run([sys.executable, "-m", "venv", VENV]).returncode == 0 and \
            subprocess.run([os.path.join(VENV, "bin", "pip"), "install", "--quiet",
                            f"mink=={MINK_VERSION}"]).returncode == 0
        if not ok:
            print(f"SKIP: cannot install mink {MINK_VERSION} into {VENV}")
            sys.exit(SKIP)
    os.execv(python, [python, os.path.abspath(__file__)] + sys.argv[1:])


def mujoco_urdf(path):
    """The URDF for MuJoCo: no meshes (kinematics and inertia only), the fingers fixed (the
    scenario holds them off the chain), fixed links kept as bodies (the tool centre point)."""
    root = ET.parse(URDF).getroot()
    for link in root.findall("link"):
        for tag in ("visual", "collision"):
            for e in link.findall(tag):
                link.remove(e)
    for joint in root.findall("joint"):
        if joint.get("name").startswith("panda_finger_joint"):
            joint.set("type", "fixed")
            for tag in ("limit", "mimic", "axis"):
                for e in joint.findall(tag):
                    joint.remove(e)
    extension = ET.SubElement(root, "mujoco")
    ET.SubElement(extension, "compiler", fusestatic="false", discardvisual="true",
                  balanceinertia="true")
    ET.ElementTree(root).write(path)


def scenario_with_far_end(build_tmp, far, times="[4.0, 8.0, 10.0]"):
    """bench/mink_compare/panda_line.yaml with the line's far end `far` (m from the start),
    reached at the first of `times`, back at the second."""
    text = open(os.path.join(HERE, "panda_line.yaml")).read()
    text = text.replace("times: [4.0, 8.0, 10.0], values: [0.5, 0.0, 0.0]",
                        f"times: {times}, values: [{far!r}, 0.0, 0.0]")
    text = text.replace("../../.deps/", os.path.join(SOURCE, ".deps") + "/")
    path = os.path.join(build_tmp, f"panda_line_{far:.4f}.yaml")
    open(path, "w").write(text)
    return path


def run_case(augtask, mujoco, mink, np, model, scenario, label):
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the load's own warnings are not this bench's
        solver = augtask.ScenarioSolver(scenario)
    dt, n = solver.period, solver.num_joints
    ticks = int(round(solver.duration / dt))
    q0 = np.array(solver.initial_q)
    data = mujoco.MjData(model)
    tip = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, TIP)
    qadr = [model.jnt_qposadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, j)]
            for j in ARM_JOINTS]

    def tip_pose(q):
        data.qpos[:] = 0.0
        data.qpos[qadr] = q
        mujoco.mj_kinematics(model, data)
        return data.xpos[tip].copy(), data.xmat[tip].reshape(3, 3).copy()

    x0 = solver.reset(q0)
    p0, R0 = tip_pose(q0)
    fk_gap = float(np.max(np.abs(p0 - x0[:3])))
    # mink: the tool's pose (position and orientation costs 1) and q3 held by a posture task on
    # that joint alone; the arm's velocity limits and its position limits 0.1 rad inside.
    configuration = mink.Configuration(model)
    q_full = np.zeros(model.nq)
    q_full[qadr] = q0
    configuration.update(q_full)
    # The costs and damping of mink's own arm examples (lm_damping 1, solve_ik damping 1e-3).
    frame = mink.FrameTask(TIP, "body", position_cost=1.0, orientation_cost=1.0, lm_damping=1.0)
    posture_cost = np.zeros(model.nv)
    posture_cost[model.jnt_dofadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT,
                                                    ARM_JOINTS[2])]] = 1.0
    posture = mink.PostureTask(model, cost=posture_cost)
    posture.set_target(q_full.copy())
    velocity = {j: float(v) for j, v in zip(ARM_JOINTS, [2.175] * 4 + [2.61] * 3)}
    limits = [mink.ConfigurationLimit(model, min_distance_from_limits=0.1),
              mink.VelocityLimit(model, velocity)]
    qa = q0.copy()
    failed = 0  # mink solves that found no solution
    vmax = np.array([velocity[j] for j in ARM_JOINTS])
    speed = {"augtask": 0.0, "mink": 0.0}  # max over steps and joints of |q_dot| / v_max
    t_aug, t_mink = [], []
    e_aug, e_mink = [], []  # (position m, orientation rad) before each step, same FK (MuJoCo)
    def error(q, p_d):
        p, R = tip_pose(q)
        r = R0 @ R.T
        angle = np.arccos(np.clip((np.trace(r) - 1.0) / 2.0, -1.0, 1.0))
        return float(np.linalg.norm(p - p_d)), float(angle)
    for k in range(ticks):
        t = k * dt
        start = time.perf_counter()
        r = solver.tick(qa, t)
        t_aug.append(time.perf_counter() - start)
        p_d = np.array(r["x_desired"][:3])
        e_aug.append(error(qa, p_d))
        qa = qa + r["dq"]
        speed["augtask"] = max(speed["augtask"], float(np.max(np.abs(r["dq"]) / dt / vmax)))
        qm = configuration.q[qadr].copy()
        e_mink.append(error(qm, p_d))
        frame.set_target(mink.SE3.from_rotation_and_translation(mink.SO3.from_matrix(R0), p_d))
        start = time.perf_counter()
        try:
            v = mink.solve_ik(configuration, [frame, posture], dt, "daqp", damping=1e-3,
                              limits=limits)
        except mink.MinkError:  # no solution (an infeasible QP): hold, and count it
            v = np.zeros(model.nv)
            failed += 1
        t_mink.append(time.perf_counter() - start)
        speed["mink"] = max(speed["mink"], float(np.max(np.abs(v[[model.jnt_dofadr[
            mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, j)] for j in ARM_JOINTS]]) / vmax)))
        configuration.integrate_inplace(v, dt)
    back = int(round(8.5 / dt))  # 0.5 s after the target is back at its start (t = 8 s)
    def summary(times, errors):
        e = np.array(errors)
        return {"us": 1e6 * float(np.median(times)), "max_pos": float(e[:, 0].max()),
                "rms_pos": float(np.sqrt(np.mean(e[:, 0] ** 2))),
                "max_rot": float(e[:, 1].max()), "pos_after": float(e[back:, 0].max()),
                "rot_after": float(e[back:, 1].max())}
    a, m = summary(t_aug, e_aug), summary(t_mink, e_mink)
    a["speed"], m["speed"], m["failed"] = speed["augtask"], speed["mink"], failed
    return fk_gap, a, m


def reach_along_x(augtask, np, tmp):
    """How far the tool's x gets along the line: the largest x of a run whose target goes 1 m
    out slowly (0.1 m/s; augtask stretches the arm as far as its limits allow)."""
    solver = augtask.ScenarioSolver(scenario_with_far_end(tmp, 1.0, "[10.0, 20.0, 30.0]"))
    q = np.array(solver.initial_q)
    x0 = solver.reset(q)
    best = 0.0
    for k in range(int(round(10.0 / solver.period))):
        r = solver.tick(q, k * solver.period)
        q = q + r["dq"]
        best = max(best, float(r["x_actual"][0] - x0[0]))
    return best


def main():
    in_venv()
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", default=os.path.join(SOURCE, "build"))
    parser.add_argument("--no-install", action="store_true",
                        help="skip (exit 77) instead of making the venv")
    args = parser.parse_args()
    sys.path.insert(0, os.path.join(os.path.abspath(args.build), "python"))
    import numpy as np
    import mujoco
    import mink
    import augtask
    import warnings
    warnings.simplefilter("ignore")
    with tempfile.TemporaryDirectory() as tmp:
        urdf = os.path.join(tmp, "panda_mujoco.urdf")
        mujoco_urdf(urdf)
        model = mujoco.MjModel.from_xml_path(urdf)
        reach = reach_along_x(augtask, np, tmp)
        print(f"mink {MINK_VERSION} (MuJoCo {mujoco.__version__}) against augtask, Panda, "
              f"tool x out {reach:.4f} m (its reach along the line, orientation held) and back")
        cases = [("line to 99.9 % of reach and back", 0.999 * reach),
                 ("line 0.1 m beyond reach and back", reach + 0.1)]
        print(f"{'case':36} {'':8} {'us/step':>8} {'max|e_p| m':>11} {'rms|e_p| m':>11} "
              f"{'max|e_o| rad':>12} "
              f"{'|e_p| m, t>=8.5s':>17} {'|e_o| rad, t>=8.5s':>19} {'max|qd|/v_max':>13}")
        for label, far in cases:
            fk_gap, a, m = run_case(augtask, mujoco, mink, np, model,
                                    scenario_with_far_end(tmp, far), label)
            if fk_gap > 1e-9:
                print(f"  (MuJoCo's and augtask's forward kinematics differ by {fk_gap:.2e} m)")
            for name, s in (("augtask", a), ("mink", m)):
                print(f"{label:36} {name:8} {s['us']:8.1f} {s['max_pos']:11.3g} {s['rms_pos']:11.3g} "
                      f"{s['max_rot']:12.3g} {s['pos_after']:17.3g} {s['rot_after']:19.3g} "
                      f"{s['speed']:13.3f}")
            print(f"{'':36} {'ratio':8} {m['us'] / a['us']:8.1f}  (mink / augtask, median "
                  f"time per step; mink found no solution on {m['failed']} steps)")


if __name__ == "__main__":
    main()
