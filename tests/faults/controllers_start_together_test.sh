#!/usr/bin/env bash
# Two controllers started together, before the plant: both answer its first state; the plant
# grants control to the first answer it takes and refuses (and counts) the other's commands;
# the other sees the granted id in the states and exits 3 within a few states. Exactly one runs on.
# Functional (plain asserts, first): exit codes 3 and 0, the ids agree, every grant to the
# winner, the winner ran the plant (>= 100 ticks), the loser's ticks (<= 10, counted in
# states, not time) and their refusals. Timing (timing.py, judged against the stall probe run
# throughout): the winner answered >= 2500 of the 3000 states; one grant only (a trip of the live winner, only lateness can cause, releases
# control and grants it again).
source "$(dirname "$0")/lib.sh"
scenario=$SRC/scenarios/puma7_kinematic.yaml
url=$(url_for "$1")
CTRL=$BUILD/controller/augtask-controller
start_stall_probe
"$CTRL" --scenario "$scenario" --lcm-url "$url" --forever --quiet --summary-json "$work/a.json" \
  > "$work/a.log" 2>&1 &
a=$!
"$CTRL" --scenario "$scenario" --lcm-url "$url" --forever --quiet --summary-json "$work/b.json" \
  > "$work/b.log" 2>&1 &
b=$!
sleep 0.5
"$BUILD/plant/augtask-plant" --scenario "$scenario" --lcm-url "$url" --mode realtime --duration 3 \
  --summary-json "$work/plant.json" > "$work/plant.log" 2>&1 || fail "plant exited non-zero"
# By now the refused one is long gone (it gives up within ms of the plant's first states).
rc_a=0; rc_b=0
kill -INT $a $b 2>/dev/null || true
wait $a || rc_a=$?
wait $b || rc_b=$?
stop_stall_probe
$PY - "$work" $rc_a $rc_b <<'PY'
import json, re, sys
from timing import TimingChecks
w, rcs = sys.argv[1], {"a": int(sys.argv[2]), "b": int(sys.argv[3])}
p = json.load(open(f"{w}/plant.json"))
c = {n: json.load(open(f"{w}/{n}.json")) for n in "ab"}
print(f"exit codes {rcs}; ticks a {c['a']['ticks']}, b {c['b']['ticks']}; plant: grants "
      f"{p['control_grants']}, refused commands of another controller {p['rejected_other_controller']}, "
      f"in control at the end {p['controller_id']}")
loser = [n for n in "ab" if rcs[n] == 3]
winner = [n for n in "ab" if rcs[n] == 0]
assert len(loser) == 1 and len(winner) == 1, f"expected one exit 3 and one exit 0, got {rcs}"
l, win = c[loser[0]], c[winner[0]]
assert l["other_controller_id"] == win["controller_id"] == p["controller_id"]
granted = [int(i) for i in re.findall(r"control granted to controller (\d+)", open(f"{w}/plant.log").read())]
assert granted and set(granted) == {win["controller_id"]}, f"control changed hands: granted to {granted}"
# It ran the plant: far more ticks than the loser's few (counted in states; how many of the 3,000
# states it answered in time is timing, below).
assert win["ticks"] >= 100, f"the winner did not run the plant ({win['ticks']} ticks)"
# Every command the loser sent (one per tick it ran, before it saw the grant) was refused.
assert l["ticks"] <= 10, f"the loser ran {l['ticks']} ticks before giving up"
assert p["rejected_other_controller"] <= l["ticks"], "refused commands the loser did not send"
assert p["rejected_other_controller"] >= 0.9 * l["ticks"] - 1, "the loser's commands were not refused"
timing = TimingChecks(f"{w}/stalls.hist")
timing.check(p["control_grants"] == 1, f"control granted {p['control_grants']} times, all to the "
             f"winner: a trip of the live winner")
timing.check(win["ticks"] >= 2500, f"the winner ticked {win['ticks']} times of the plant's 3000 states")
timing.finish()
PY
