#!/usr/bin/env bash
# The Panda, the UR5 and the xArm7 exactly as example-robot-data ships them (scripts/setup unpacks
# them into .deps/robots/share/example-robot-data; nothing is downloaded here), through the
# scenarios of examples/published/: checked (augtask-scenario), run in-process (augtask-offline),
# through scripts/run in lockstep (plant + controller over LCM) and rendered with their own meshes:
# every mesh found from where the URDF lies, the COLLADA visuals converted (no mesh warning), the
# Panda's fingers (one a mimic joint) held fixed. Every bound of each scenario passes. Then the
# pair's exit follows the bounds: the Panda with a bound it cannot meet makes augtask-offline,
# augtask-controller and scripts/run exit 4, naming the bound. All checks are functional.
# usage: published_arms_test.sh PORT
source "$(dirname "$0")/lib.sh"
robots=$SRC/.deps/robots/share/example-robot-data/robots
[ -d "$robots/panda_description" ] || fail "$robots: missing (run scripts/setup)"
for arm in panda ur5 xarm7; do
  scenario=$SRC/examples/published/$arm.yaml
  "$BUILD/tools/augtask-scenario" "$scenario" > "$work/$arm.check" 2>&1 ||
    fail "$arm: augtask-scenario: $(cat "$work/$arm.check")"
  "$BUILD/controller/augtask-offline" --scenario "$scenario" --csv "$work/${arm}_ideal.csv" --quiet ||
    fail "$arm: augtask-offline exit $?"
  rc=0
  "$SRC/scripts/run" "$scenario" --mode lockstep --lcm-url "$(url_for "$1")" --out "$work/$arm" \
    --no-figures > "$work/$arm.console" 2>&1 || rc=$?
  [ $rc -eq 0 ] || fail "$arm: scripts/run exit $rc: $(tail -20 "$work/$arm.console")"
  ! grep -q "mesh(es) missing" "$work/$arm.console" "$work/$arm/plant.log" ||
    fail "$arm: a mesh warning: $(grep -h "mesh(es)" "$work/$arm.console" "$work/$arm/plant.log")"
  grep -q "| bounds.max_e_pos .* pass |" "$work/$arm/report.md" || fail "$arm: $(cat "$work/$arm/report.md")"
  ! grep -q "FAIL" "$work/$arm/report.md" || fail "$arm: $(grep FAIL "$work/$arm/report.md")"
  [ -s "$work/$arm/video.mp4" ] || fail "$arm: no video"
  echo "$arm: $(grep -h 'bounds.max_e_pos' "$work/$arm/report.md" | grep -o '[0-9.e+-]* m at t = [0-9.]* s')"
done
grep -q "2 joint(s) off the base-to-tip chain held fixed: panda_finger_joint1, panda_finger_joint2" \
  "$work/panda.console" || fail "the Panda's fingers: $(grep -h note "$work/panda.console")"
# The fingers' note once on the renderer's console, not once per render worker.
[ "$(grep -c "held fixed" "$work/panda.console")" -eq 1 ] ||
  fail "the note $(grep -c "held fixed" "$work/panda.console") times"
$PY - "$work" <<'PY'
import csv, sys
w = sys.argv[1]
for arm in ("panda", "ur5", "xarm7"):
    a = list(csv.DictReader(open(f"{w}/{arm}_ideal.csv")))
    b = list(csv.DictReader(open(f"{w}/{arm}/run.csv")))
    assert len(a) == len(b) == 2000, f"{arm}: rows {len(a)} {len(b)}"
    worst = max(abs(float(ra[k]) - float(rb[k])) for ra, rb in zip(a, b) for k in ra)
    assert worst <= 1e-9, f"{arm}: the pair differs from the in-process run by {worst}"
    print(f"{arm}: the pair reproduces the in-process run to {worst:.3g}")
PY
# A bound the Panda cannot meet: every process that judges the run says so and exits 4.
sed -e 's/max_e_pos: 1.0e-4/max_e_pos: 1.0e-7/' -e "s|urdf: ../../|urdf: $SRC/|" \
  "$SRC/examples/published/panda.yaml" > "$work/tight.yaml"
grep -q "max_e_pos: 1.0e-7" "$work/tight.yaml" || fail "sed"
rc=0
"$BUILD/controller/augtask-offline" --scenario "$work/tight.yaml" --csv "$work/tight.csv" --quiet \
  2> "$work/tight_offline.err" || rc=$?
[ $rc -eq 4 ] || fail "augtask-offline on an exceeded bound: exit $rc"
grep -q "augtask-offline: bound exceeded: bounds.max_e_pos" "$work/tight_offline.err" ||
  fail "offline: $(cat "$work/tight_offline.err")"
rc=0
"$SRC/scripts/run" "$work/tight.yaml" --mode lockstep --lcm-url "$(url_for "$1")" \
  --out "$work/tight" --no-render --quiet > "$work/tight.console" 2>&1 || rc=$?
[ $rc -eq 4 ] || fail "scripts/run on an exceeded bound: exit $rc: $(tail "$work/tight.console")"
grep -q "augtask-controller: bound exceeded: bounds.max_e_pos" "$work/tight/controller.log" ||
  fail "the controller did not name the bound: $(tail -5 "$work/tight/controller.log")"
echo "published_arms: ok"
