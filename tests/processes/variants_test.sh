#!/usr/bin/env bash
# Solver variants through the real processes (lockstep): those that stay within the joints'
# velocity limits reproduce their in-process ideal run (to 1e-9; beyond the limits the plant
# clamps, the ideal run does not), and none puts anything non-finite or out of limits on the
# wire, not even the undamped pseudo-inverse at a singularity: the controller's guard holds.
# All checks are functional: lockstep has no deadlines (no timing checks, no stall probe).
# usage: variants_test.sh PORT
source "$(dirname "$0")/lib.sh"
port=$1
check() {  # SCENARIO VARIANT same|clamped
  local scenario=$SRC/scenarios/$1.yaml out=$work/$1_$2
  "$SRC/scripts/run" "$scenario" --mode lockstep --lcm-url "$(url_for "$port")" --out "$out" \
    --no-render --quiet --solver-variant "$2"
  "$BUILD/controller/augtask-offline" --scenario "$scenario" --solver-variant "$2" \
    --csv "$out/ideal.csv" --quiet
  $PY - "$out" "$2" "$3" <<'PY'
import csv, json, math, sys
out, variant, same = sys.argv[1], sys.argv[2], sys.argv[3] == "same"
a = list(csv.reader(open(out + "/ideal.csv"))); b = list(csv.reader(open(out + "/run.csv")))
assert a[0] == b[0] and len(a) == len(b), f"{variant}: shapes differ"
worst = max(abs(float(x) - float(y)) for ra, rb in zip(a[1:], b[1:]) for x, y in zip(ra, rb))
assert not same or worst <= 1e-9, f"{variant}: lockstep differs from ideal by {worst}"
assert all(math.isfinite(float(x)) for r in b[1:] for x in r), f"{variant}: non-finite value"
plant = json.load(open(out + "/plant_summary.json"))
ctrl = json.load(open(out + "/controller_summary.json"))
for k in ("rejected_non_finite", "rejected_out_of_limits"):
    assert plant.get(k, 0) == 0, f"{variant}: plant {k} = {plant.get(k)}"
print(f"{out}: {len(b)-1} ticks, max |lockstep - ideal| {worst:.3g}, "
      f"failed (held) ticks {ctrl['failed_ticks']}")
if variant == "pinv":
    assert ctrl["failed_ticks"] > 0, "pinv never failed: the case studies are singular"
PY
}
check planar2_line dls clamped      # 274 rad/s > the URDF's 30 rad/s
check planar2_line pinv clamped
check puma7_kinematic pinv same     # held from t = 0
check puma7_artificial task_priority same
check puma7_artificial dls same
echo "variants through the processes: ok"
