#!/usr/bin/env bash
# One controller at a time (issue 12, item 3), on the real processes: a second controller
# started while the first one runs sees from the states that another controller holds the
# plant, says so and exits non-zero within 1 s, having moved nothing; commands from another
# controller id (augtask-inject other-controller) are refused and counted by the plant and never
# applied. Control passes to a third controller only after the first one was killed and the
# plant's watchdog held the arm.
# Functional (plain asserts, first): the second controller starts once the first has control,
# exits non-zero saying why, having run no tick; the other id's commands are refused (>= 98%)
# and never applied; the third starts once the plant held and released the first, is granted
# control after the hold and keeps it (> 1500 ticks). Timing (timing.py, judged against the
# stall probe run throughout): the second controller gives up within 1 s of its start; control
# granted exactly twice and released once (a live controller's watchdog trip, only lateness
# can cause, releases it and grants it again).
source "$(dirname "$0")/lib.sh"
scenario=$SRC/scenarios/puma7_kinematic.yaml
url=$(url_for "$1")
CTRL=$BUILD/controller/augtask-controller
start_logger "$url"
start_stall_probe
start_plant "$scenario" "$url" 7
start_controller "$scenario" "$url"
sleep 1.5
wait_for_plant_control granted
# The second controller: refused.
t0=$(date +%s%N)
rc=0
"$CTRL" --scenario "$scenario" --lcm-url "$url" --forever \
  --summary-json "$work/second.json" > "$work/second.log" 2>&1 || rc=$?
t1=$(date +%s%N)
[ $rc -ne 0 ] || fail "the second controller exited 0: $(cat "$work/second.log")"
grep -q "augtask-controller: the plant is controlled by another controller (id [0-9]*); exiting" \
  "$work/second.log" || fail "the second controller did not say why it exits: $(cat "$work/second.log")"
give_up_ms=$(( (t1 - t0) / 1000000 ))
echo "second controller: exit $rc after $give_up_ms ms (start-up included)"
# Commands from another controller id, answering the current state (a stranger that copies
# the session id and the seq): refused, counted, not applied.
"$INJECT" --lcm-url "$url" --target command --kind other-controller --count 200 --rate 1000 \
  --joints 7 --sent-csv "$work/forged.csv" > /dev/null
sleep 0.5
# The first controller dies; the plant holds; then a third one takes over.
kill -KILL $controller; wait $controller 2>/dev/null || true
sleep 0.5
wait_for_plant_control released  # else the third would see the first's id and give up
"$CTRL" --scenario "$scenario" --lcm-url "$url" --forever --quiet \
  --summary-json "$work/third.json" > "$work/third.log" 2>&1 &
third=$!
wait $plant || fail "plant exited non-zero"
kill -INT $third; wait $third || fail "the third controller exited non-zero: $(cat "$work/third.log")"
stop_stall_probe
stop_logger
to_csv "$scenario"
$PY - "$work" "$(dirname "$0")" "$give_up_ms" <<'PY'
import json, re, sys
w = sys.argv[1]
give_up_ms = int(sys.argv[3])
sys.path.insert(0, sys.argv[2])
from states import plant_states, applied_forgeries
from stalls import describe
from timing import TimingChecks
timing = TimingChecks(f"{w}/stalls.hist")
stalls = timing.stalls
p = json.load(open(f"{w}/plant.json"))
second = json.load(open(f"{w}/second.json")); third = json.load(open(f"{w}/third.json"))
log = open(f"{w}/plant.log").read()
grants = [(int(a), int(b)) for a, b in re.findall(r"control granted to controller (\d+) at seq (\d+)", log)]
releases = [int(a) for a in re.findall(r"control of controller (\d+) released", log)]
holds = [int(s) for s in re.findall(r"watchdog: .* holding at seq (\d+)", log)]
rows = plant_states(f"{w}/states.csv", session=p["session_id"])
hits, forged = applied_forgeries(rows, f"{w}/forged.csv")
print(f"plant: grants {grants}, releases {releases}, watchdog holds at {holds}; refused commands "
      f"of another controller {p['rejected_other_controller']} (200 forged sent: {forged} recorded); "
      f"states at a forged position {hits}")
print(f"second controller: ticks {second['ticks']}, gave up on controller {second['other_controller_id']}; "
      f"third controller {third['controller_id']}: ticks {third['ticks']}")
print(describe(stalls))
# The plant's control events in order. A live controller's trip (lateness) releases control
# and the same controller is granted it again: the functional checks allow such pairs, the
# timing check below does not.
events = []
for line in log.splitlines():
    if m := re.search(r"control granted to controller (\d+) at seq (\d+)", line):
        events.append(("grant", int(m[1]), int(m[2])))
    elif m := re.search(r"control of controller (\d+) released", line):
        events.append(("release", int(m[1]), None))
    elif m := re.search(r"watchdog: .* holding at seq (\d+)", line):
        events.append(("hold", None, int(m[1])))
third_id = third["controller_id"]
assert second["ticks"] == 0, "the refused controller ran ticks (and sent commands)"
assert len(grants) >= 2, f"expected control granted twice (first, third), got {grants}"
first_id = grants[0][0]
assert second["other_controller_id"] == first_id, "the second controller named another id"
assert grants[-1][0] == third_id, "control went to someone else than the third"
k = next(i for i, e in enumerate(events) if e[0] == "grant" and e[1] == third_id)
before, after = events[:k], events[k + 1:]
assert all(e[1] == first_id for e in before if e[0] != "hold") and \
    all(e[1] == third_id for e in after if e[0] != "hold"), \
    f"control went to someone else than the first, then the third: {grants}, released {releases}"
# Control passed only after the plant held: the first's release is the watchdog's, before the
# third's grant, which comes after the hold.
control = [e for e in before if e[0] != "hold"]
assert control and control[-1] == ("release", first_id, None), \
    f"the third granted before the first's release: {events[:k + 1]}"
last_hold = [e[2] for e in before if e[0] == "hold"]
assert last_hold and events[k][2] > last_hold[-1], \
    f"third granted at seq {events[k][2]} before the hold ({last_hold})"
assert p["rejected_other_controller"] >= 0.98 * 200, "other controllers' commands not refused"
assert hits == 0, f"{hits} plant states at a forged command's position: it was applied"
assert third["ticks"] > 1500, "the third controller did not take over"
assert p["controller_id"] == third_id, "the plant ends under another controller"
timing.check(give_up_ms < 1000, f"the second controller took {give_up_ms} ms to give up (>= 1 s)")
# Timing: control granted exactly twice and released once, i.e. no trip of a live controller.
timing.check(len(grants) == 2, f"expected control granted twice (first, third), got {grants}")
timing.check(releases == [first_id], f"control released {releases}, expected once, from the first")
timing.finish()
PY
