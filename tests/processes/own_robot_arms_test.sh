#!/usr/bin/env bash
# Your own robot, two more shapes of task (tests/data/):
# - a six-joint arm (the UR5's kinematic parameters) with a one-row constraint task (tool
#   position, rx and ry as the end-effector task, rz as the constraint), through the real plant
#   and controller in lockstep: the run reproduces the in-process one and every row tracks to
#   1e-4 (measured: 1.4e-6 m, 4.5e-9 rad, 6.3e-12 rad);
# - the worked example's seven-joint arm with the elbow as the constraint: the sideways (y)
#   coordinate of the elbow point (a row on link4), through the processes in lockstep: the run
#   reproduces the in-process one and every row tracks to 1e-4 (measured: 1.5e-6 m, 1.1e-6 rad,
#   elbow 1.6e-7 m; min sigma-hat 0.074);
# - a seven-joint arm with an elbow offset (the Franka Panda's parameters) with the elbow joint
#   q4 as the constraint beside the full tool pose: a finding, not a recipe. The offset leaves q4
#   almost fixed by the pose, so sigma-hat falls below epsilon and the run is damped (measured:
#   min sigma-hat 1.2e-11); the same task on examples/own_robot/arm7.urdf (a spherical wrist, no
#   offset) is singular too. The test keeps the finding true.
# All checks are functional: lockstep has no deadlines (no timing checks, no stall probe).
# usage: own_robot_arms_test.sh PORT
source "$(dirname "$0")/lib.sh"
data=$SRC/tests/data/scenarios
six=$data/arm6_rz_constraint.yaml
"$SRC/scripts/run" "$six" --mode lockstep --lcm-url "$(url_for "$1")" --out "$work/six" --no-render --quiet
"$BUILD/controller/augtask-offline" --scenario "$six" --csv "$work/six_ideal.csv" --quiet
elbow=$data/arm7_elbow_y.yaml
"$SRC/scripts/run" "$elbow" --mode lockstep --lcm-url "$(url_for "$1")" --out "$work/elbow_y" --no-render --quiet
"$BUILD/controller/augtask-offline" --scenario "$elbow" --csv "$work/elbow_y_ideal.csv" --quiet
"$BUILD/controller/augtask-offline" --scenario "$data/elbow_offset7_q4_constraint.yaml" \
  --csv "$work/elbow.csv" --quiet
sed -e 's/component: q3, priority: constraint/component: q4, priority: constraint/' \
  -e 's|urdf: arm7.urdf|urdf: '"$SRC"'/examples/own_robot/arm7.urdf|' \
  "$SRC/examples/own_robot/arm7_circle.yaml" > "$work/arm7_q4.yaml"
grep -q "component: q4, priority: constraint" "$work/arm7_q4.yaml" || { echo "FAIL: sed"; exit 1; }
"$BUILD/controller/augtask-offline" --scenario "$work/arm7_q4.yaml" --csv "$work/arm7_q4.csv" --quiet
$PY - "$work" <<'PY'
import csv, sys
w = sys.argv[1]
rows = lambda f: list(csv.DictReader(open(f"{w}/{f}")))
a, b = rows("six_ideal.csv"), rows("six/run.csv")
assert len(a) == len(b) == 2000, f"rows: ideal {len(a)}, processes {len(b)}"
worst = max(abs(float(ra[k]) - float(rb[k])) for ra, rb in zip(a, b) for k in ra)
mx = lambda r, k: max(abs(float(x[k])) for x in r)
mn = lambda r, k: min(float(x[k]) for x in r)
print(f"arm6, rz as a 1-row constraint: lockstep vs ideal {worst:.3g}; errors max "
      f"{mx(b, 'e_pos'):.3g} m, {mx(b, 'e_rot'):.3g} rad, rz {mx(b, 'e_c'):.3g} rad; "
      f"min sigma-hat {mn(b, 'sigma_hat'):.3g}")
assert b[0]["e_c"] is not None and "xd_rz" in b[0], "rz row missing from the run CSV"
assert worst <= 1e-9, f"lockstep differs from the in-process run by {worst}"
assert mx(b, "e_pos") <= 1e-4 and mx(b, "e_rot") <= 1e-4 and mx(b, "e_c") <= 1e-4, "tracking"
assert mn(b, "sigma_hat") > 0.03, "the 6-DOF task came near a singularity"
a, b = rows("elbow_y_ideal.csv"), rows("elbow_y/run.csv")
assert len(a) == len(b) == 4000, f"rows: ideal {len(a)}, processes {len(b)}"
assert "x_link4.y" in b[0], "the elbow row is missing from the run CSV"
worst = max(abs(float(ra[k]) - float(rb[k])) for ra, rb in zip(a, b) for k in ra)
print(f"arm7, elbow y (link4) as the constraint: lockstep vs ideal {worst:.3g}; errors max "
      f"{mx(b, 'e_pos'):.3g} m, {mx(b, 'e_rot'):.3g} rad, elbow {mx(b, 'e_c'):.3g} m; "
      f"min sigma-hat {mn(b, 'sigma_hat'):.3g}")
assert worst <= 1e-9, f"lockstep differs from the in-process run by {worst}"
assert mx(b, "e_pos") <= 1e-4 and mx(b, "e_rot") <= 1e-4 and mx(b, "e_c") <= 1e-4, "tracking"
assert mn(b, "sigma_hat") > 0.03, "the elbow task came near a singularity"
for name, f in (("elbow-offset arm, q4 held", "elbow.csv"), ("arm7, q4 held", "arm7_q4.csv")):
    r = rows(f)
    print(f"{name}: min sigma-hat {mn(r, 'sigma_hat'):.3g}, damped ticks "
          f"{sum(float(x['lambda']) > 0 for x in r)} of {len(r)}, max tool error {mx(r, 'e_pos'):.3g} m")
    assert mn(r, "sigma_hat") < 0.03, f"{name}: the elbow joint is no longer a near-dependent constraint"
PY
echo "own_robot_arms: ok"
