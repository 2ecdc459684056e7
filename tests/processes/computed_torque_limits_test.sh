#!/usr/bin/env bash
# Joint limits on the physics plant (issue 21, (e)): a published arm (the Panda, the iiwa14) on
# the computed-torque servo with the URDF's efforts (no raised efforts), plant + controller in
# lockstep. A 0.15 m triangle in x (its corners reverse the velocity at once): every joint's
# speed, measured from the plant's states (states.csv, MuJoCo's qvel), stays within the URDF's
# velocity limit. The same amplitude as a sine, a smooth reference within the limits: the tool
# tracks to <= 1 mm / 1 mrad once the start is over (t >= 0.5 s; the sine starts at 0.24 m/s from
# rest, which the acceleration limits spread over the first ~0.1 s). Both: no torque
# saturation, the plant's limiter clamps nothing, no failed tick.
# All checks are functional: lockstep has no deadlines.
# usage: computed_torque_limits_test.sh SCENARIO PORT (SCENARIO: tests/data/scenarios/
# SCENARIO.yaml, named ..._triangle; its sine is written beside the run, the URDF's path resolved)
source "$(dirname "$0")/lib.sh"
scenarios=$SRC/tests/data/scenarios
triangle=$scenarios/$1.yaml
sine=$work/${1%_triangle}_sine.yaml
[ -f "$triangle" ] && [ "${1%_triangle}" != "$1" ] || fail "no scenario $triangle named ..._triangle"
sed -e 's/type: triangle/type: sine/' -e "s/name: $1/name: ${1%_triangle}_sine/" \
  -e "s#urdf: \([^/]\)#urdf: $scenarios/\1#" "$triangle" > "$sine"
grep -q "type: sine" "$sine" || fail "no sine variant"
for s in "$triangle" "$sine"; do
  out=$work/$(basename "$s" .yaml)
  "$SRC/scripts/run" "$s" --mode lockstep --lcm-url "$(url_for "$2")" --out "$out" --no-render --quiet
  "$BUILD/tools/augtask-scenario" "$s" > "$out/scenario.json"
done
$PY - "$work/$1" "$work/${1%_triangle}_sine" <<'PY'
import csv, json, sys
bad = []
for d in sys.argv[1:]:
    name = d.rsplit("/", 1)[1]
    # the URDF's (the maker's) limits, not the scenario's plant.velocity_limit, which may be lower
    v_max = [j["velocity"] for j in json.load(open(f"{d}/scenario.json"))["robot"]["joints"]]
    states = list(csv.DictReader(open(f"{d}/states.csv")))
    ratio = [max(abs(float(r[f"v{i + 1}"])) for r in states) / v for i, v in enumerate(v_max)]
    rows = list(csv.DictReader(open(f"{d}/run.csv")))
    after = [r for r in rows if float(r["t"]) >= 0.5]
    e_pos = max(float(r["e_pos"]) for r in after)
    e_rot = max(float(r["e_rot"]) for r in after)
    plant = json.load(open(f"{d}/plant_summary.json"))
    ctrl = json.load(open(f"{d}/controller_summary.json"))
    print(f"{name}: {len(states)} states, max |v| / v_max per joint "
          + " ".join(f"{x:.3f}" for x in ratio)
          + f"; after 0.5 s e_pos {e_pos * 1e3:.3f} mm, e_rot {e_rot * 1e3:.3f} mrad;"
          + f" limited ticks {ctrl['limited_ticks']}, torque saturated {plant['torque_saturated_ticks']}")
    if len(states) < 8000: bad.append(f"{name}: {len(states)} states, not the run's 8000")
    if max(ratio) > 1.0: bad.append(f"{name}: a joint beyond its speed limit ({max(ratio):.3f}x)")
    clamps = {k: plant[k] for k in plant if k.startswith("limited_")}
    if any(clamps.values()): bad.append(f"{name}: the plant's limiter clamped {clamps}")
    if plant["torque_saturated_ticks"]: bad.append(f"{name}: torque saturated")
    if ctrl["failed_ticks"]: bad.append(f"{name}: {ctrl['failed_ticks']} failed ticks")
    if name.endswith("_sine") and (e_pos > 1e-3 or e_rot > 1e-3):
        bad.append(f"{name}: {e_pos * 1e3:.3f} mm / {e_rot * 1e3:.3f} mrad after 0.5 s (bound 1 mm / 1 mrad)")
for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
PY
echo "computed_torque_limits: ok"
