"""Judges a run of the controller on Drake's simulated iiwa (drake_iiwa_test.sh) from what the
arm reported, not from what the controller says: the tool pose is Drake's own forward kinematics
(MultibodyPlant on the scenario's URDF) of the positions in each IIWA_STATUS; the reference is
the scenario's circle recomputed here from its radius and period (y = y0 - r + r cos wt,
z = z0 + r sin wt, x and the orientation held), t from the first status the controller answered. Also: no command outside
the driver's limits less its margin and no protocol error (the sim's report), the controller's
own counters (summary). Prints the numbers; exits non-zero with the first failure.

usage: check_iiwa_run.py SCENARIO URDF POSITIONS_CSV SIM_REPORT_JSON CONTROLLER_SUMMARY_JSON DURATION
"""
import json
import math
import sys

import numpy as np
import yaml
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import MultibodyPlant

AFTER, POS_TOL, ROT_TOL = 0.5, 2e-3, 5e-3


def circle_of(scenario):
    """(radius, period) of the scenario's circle on y-z, everything else held (checked)."""
    tasks = yaml.safe_load(open(scenario))["tasks"]
    ref = [t["reference"] for t in tasks]
    primary = [r for r in ref if r["type"] == "circle" and "radius" in r]
    assert len(primary) == 1 and primary[0]["plane"] == ["y", "z"], "one circle on [y, z] expected"
    assert all(r["type"] in ("circle", "constant") for r in ref), "other rows must be held"
    assert "phase" not in primary[0] and "centre_offset" not in primary[0]
    return primary[0]["radius"], primary[0]["period"]


def main(scenario, urdf, positions_csv, sim_json, summary_json, duration):
    RADIUS, PERIOD = circle_of(scenario)
    plant = MultibodyPlant(time_step=0.0)
    iiwa = Parser(plant).AddModels(urdf)[0]
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base", iiwa))
    plant.Finalize()
    context = plant.CreateDefaultContext()
    tool = plant.GetFrameByName("iiwa_link_ee", iiwa)
    sim = json.load(open(sim_json))
    summary = json.load(open(summary_json))
    rows = {}
    for line in open(positions_csv):
        f = line.split(",")
        rows[int(f[0])] = [float(x) for x in f[1:8]]
    u0 = sim["first_answered_utime"]
    assert u0 is not None and u0 in rows, "no status was answered"

    def pose(q):
        plant.SetPositions(context, iiwa, q)
        return plant.CalcRelativeTransform(context, plant.world_frame(), tool)

    X0 = pose(rows[u0])
    p0, R0 = X0.translation(), X0.rotation()
    w = 2 * math.pi / PERIOD
    worst_p = worst_r = 0.0
    n = 0
    for utime in sorted(rows):
        t = (utime - u0) * 1e-6
        if t < AFTER or t > duration:
            continue
        X = pose(rows[utime])
        ref = p0 + np.array([0.0, -RADIUS + RADIUS * math.cos(w * t), RADIUS * math.sin(w * t)])
        e_p = np.linalg.norm(X.translation() - ref)
        e_r = R0.inverse().multiply(X.rotation()).ToAngleAxis().angle()
        worst_p, worst_r, n = max(worst_p, e_p), max(worst_r, e_r), n + 1
    print(f"check_iiwa_run: {n} statuses from t = {AFTER} s to {duration} s (Drake's kinematics "
          f"of IIWA_STATUS positions): max |e_pos| {worst_p * 1e3:.3f} mm, max |e_rot| "
          f"{worst_r * 1e3:.3f} mrad (bounds {POS_TOL * 1e3:g} mm, {ROT_TOL * 1e3:g} mrad)")
    print(f"check_iiwa_run: protocol errors {sim['protocol_errors']} {sim['errors']}, commands "
          f"{sim['commands']}, controller: iiwa_commands_limited {summary['iiwa_commands_limited']}"
          f", iiwa_statuses_rejected {summary['iiwa_statuses_rejected']}, states_rejected "
          f"{summary['states_rejected']}, failed_ticks {summary['failed_ticks']}")
    expected = round(duration / 0.005)
    assert n >= expected - round(AFTER / 0.005) - 2, f"only {n} statuses judged"
    assert summary["finished"] and summary["ticks"] == expected, \
        f"controller: finished {summary['finished']}, ticks {summary['ticks']} != {expected}"
    assert worst_p <= POS_TOL, f"tool {worst_p * 1e3:.3f} mm from its reference > 2 mm"
    assert worst_r <= ROT_TOL, f"tool orientation {worst_r * 1e3:.3f} mrad off > 5 mrad"
    assert sim["protocol_errors"] == 0, f"protocol errors at the arm: {sim['errors']}"
    assert sim["errors"]["outside_limits"] == 0, "a command outside the driver's limits"
    assert summary["iiwa_statuses_rejected"] == 0 and summary["states_rejected"] == 0, \
        "statuses rejected by the controller"
    assert summary["failed_ticks"] == 0, "failed ticks"


if __name__ == "__main__":
    main(*sys.argv[1:6], float(sys.argv[6]))
