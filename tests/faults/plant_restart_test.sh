#!/usr/bin/env bash
# The plant is killed and restarted: the controller notices the silence, stops commanding,
# re-initialises on the new plant's first state and carries on without a jump.
# Functional (plain asserts, first): the first plant is killed only once the controller has
# control of it; two sessions in the log; the controller lost the first plant and initialised
# twice; it engaged the new plant for >= 80% of its ticks (answers counted on time or late);
# no joint jumped; both processes exit 0. Timing (timing.py, judged against the stall probe run
# throughout): >= 80% of the new plant's ticks answered on time.
source "$(dirname "$0")/lib.sh"
scenario=$SRC/scenarios/puma7_kinematic.yaml
url=$(url_for "$1")
start_logger "$url"
start_stall_probe
start_controller "$scenario" "$url"
start_plant "$scenario" "$url" 30
sleep 2
wait_for_plant_control granted
kill -KILL $plant; wait $plant 2>/dev/null || true
sleep 1
start_plant "$scenario" "$url" 2
wait $plant || fail "second plant exited non-zero"
kill -INT $controller; wait $controller || fail "controller exited non-zero"
stop_stall_probe
stop_logger
to_csv "$scenario"
$PY - "$work" "$(dirname "$0")" <<'PY'
import csv, json, sys
w = sys.argv[1]
p = json.load(open(f"{w}/plant.json")); c = json.load(open(f"{w}/controller.json"))
rows = list(csv.DictReader(open(f"{w}/states.csv")))
sessions = []
for r in rows:
    if not sessions or sessions[-1] != r["session"]:
        sessions.append(r["session"])
sys.path.insert(0, sys.argv[2])
from states import plant_states, steps_per_tick
step = max(s for _, s in steps_per_tick(plant_states(f"{w}/states.csv", session=int(sessions[-1]))))
engaged = p["ticks_on_time"] + p["deadline_misses"]
print(f"plant restart: controller plant losses {c['plant_losses']}, initialisations {c['initialisations']}; "
      f"new plant: {p['ticks_on_time']} of {p['ticks']} ticks answered on time; largest step {step:.2e} rad")
assert len(sessions) == 2
assert c["plant_losses"] >= 1 and c["initialisations"] == 2
assert engaged >= 0.8 * p["ticks"], \
    f"the controller did not carry on with the new plant: {engaged} of {p['ticks']} ticks engaged"
assert step < 5e-3, "a joint jumped"
from stalls import describe
from timing import TimingChecks
timing = TimingChecks(f"{w}/stalls.hist")
print(describe(timing.stalls))
timing.check(p["ticks_on_time"] >= 0.8 * p["ticks"],
             f"only {p['ticks_on_time']} of the new plant's {p['ticks']} ticks answered on time (< 80%)")
timing.finish()
PY
