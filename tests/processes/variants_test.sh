#!/usr/bin/env bash
# Solver variants through the real processes (lockstep) reproduce their in-process ideal run
# (to 1e-9): the solver keeps the joint limits itself, the same in both, so the plant's limiter
# has nothing to clamp (its counters stay 0); none puts anything non-finite or out of limits on
# the wire, not even the undamped pseudo-inverse at a singularity, whose steps are limited.
# All checks are functional: lockstep has no deadlines (no timing checks, no stall probe).
# usage: variants_test.sh PORT
source "$(dirname "$0")/lib.sh"
port=$1
check() {  # SCENARIO VARIANT same|clamped
  local scenario=$SRC/scenarios/$1.yaml out=$work/$1_$2
  "$SRC/scripts/run" "$scenario" --mode lockstep --lcm-url "$(url_for "$port")" --out "$out" \
    --no-render --quiet --solver-variant "$2"
  local rc=0
  "$BUILD/controller/augtask-offline" --scenario "$scenario" --solver-variant "$2" \
    --csv "$out/ideal.csv" --quiet || rc=$?
  # The undamped pseudo-inverse at an exact singularity fails its solve and holds: exit 4.
  [ "$rc" -eq 0 ] || { [ "$2" = pinv ] && [ "$rc" -eq 4 ]; } || fail "augtask-offline $2: exit $rc"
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
clamped = {k: v for k, v in plant.items() if k.startswith("limited_") and v}
assert not clamped, f"{variant}: the plant's limiter clamped {clamped}"
print(f"{out}: {len(b)-1} ticks, max |lockstep - ideal| {worst:.3g}, "
      f"failed (held) ticks {ctrl['failed_ticks']}, limited {ctrl['limited_ticks']}")
if variant == "pinv":
    assert ctrl["failed_ticks"] + ctrl["limited_ticks"] > 0, \
        "pinv neither limited nor failed: the case studies are singular"
PY
}
check planar2_line dls same         # 274 rad/s unlimited, > the URDF's 30 rad/s
check planar2_line pinv same
check puma7_kinematic pinv same     # held from t = 0
check puma7_artificial task_priority same
check puma7_artificial dls same
echo "variants through the processes: ok"
