#!/usr/bin/env bash
# Generic bounds (docs/scenario.md "Bounds") can fail: the worked example (examples/own_robot,
# claims: none) through scripts/run in lockstep with bounds it meets writes report.md with
# passing bound rows, the standard figures, and exits 0; the same run with max_e_pos and
# max_joint_speed ten times below what it measured exits 4, and augtask-report on its CSV exits 4
# with a FAIL (bound) row per exceeded bound.
# All checks are functional: lockstep has no deadlines (no timing checks, no stall probe).
# usage: report_bounds_test.sh PORT
source "$(dirname "$0")/lib.sh"
url=$(url_for "$1")
base=$SRC/examples/own_robot/arm7_circle.yaml
# Copies beside the URDF (relative paths resolve from the scenario's folder).
sed '/^render:/,$d' "$base" > "$work/base.yaml"
sed -i "s#urdf: arm7.urdf#urdf: $SRC/examples/own_robot/arm7.urdf#" "$work/base.yaml"
{ cat "$work/base.yaml"; echo "bounds: {max_e_pos: 1.0e-4, max_e_rot: 1.0e-4, max_e_constraint: 1.0e-4, max_joint_speed: 1.5}"; } > "$work/met.yaml"
"$SRC/scripts/run" "$work/met.yaml" --mode lockstep --lcm-url "$url" --out "$work/met" --no-render --figures \
  --quiet ||
  fail "scripts/run with bounds it meets: exit $?"
cat "$work/met/report.md"
[ "$(grep -c "^| bounds\..* | pass |$" "$work/met/report.md")" = 4 ] || fail "not 4 passing bound rows"
# Ten times below what the run measured (read from its own report).
read -r e_pos speed < <($PY - "$work/met/run.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
e = max(float(r["e_pos"]) for r in rows)
q = [[float(r[f"q{i}"]) for i in range(1, 8)] for r in rows]
t = [float(r["t"]) for r in rows]
v = max(abs(b[i] - a[i]) / (tb - ta) for a, b, ta, tb in zip(q, q[1:], t, t[1:]) for i in range(7))
print(e / 10, v / 10)
PY
)
{ cat "$work/base.yaml"; echo "bounds: {max_e_pos: $e_pos, max_e_rot: 1.0e-4, max_joint_speed: $speed}"; } > "$work/tight.yaml"
rc=0; "$SRC/scripts/run" "$work/tight.yaml" --mode lockstep --lcm-url "$url" --out "$work/tight" --no-figures \
  --quiet 2> "$work/tight.err" || rc=$?
[ $rc -eq 4 ] || fail "scripts/run with bounds 10x below the run: exit $rc, want 4 ($(cat "$work/tight.err"))"
grep -q "a scenario bound was exceeded" "$work/tight.err" || fail "scripts/run did not say which bound"
rc=0; "$BUILD/tools/augtask-report" --scenario "$work/tight.yaml" --csv "$work/tight/run.csv" > "$work/tight.md" || rc=$?
cat "$work/tight.md"
[ $rc -eq 4 ] || fail "augtask-report: exit $rc, want 4"
grep -q "^| bounds.max_e_pos .* FAIL (bound) |$" "$work/tight.md" || fail "no failing max_e_pos row"
grep -q "^| bounds.max_joint_speed .* FAIL (bound) |$" "$work/tight.md" || fail "no failing max_joint_speed row"
grep -q "^| bounds.max_e_rot .* pass |$" "$work/tight.md" || fail "max_e_rot should still pass"
[ ! -d "$work/tight/figures" ] || fail "--no-figures made figures"
ls "$work/met/figures" | tr '\n' ' ' | grep -q "errors.png joints.png sigma_lambda_w.png task_path.png" ||
  fail "scripts/run made no standard figures: $(ls "$work/met/figures")"
echo PASS
