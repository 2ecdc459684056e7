#!/usr/bin/env bash
# The plant is killed and restarted: the controller notices the silence, stops commanding,
# re-initialises on the new plant's first state and carries on without a jump.
source "$(dirname "$0")/lib.sh"
scenario=$SRC/scenarios/puma7_kinematic.yaml
url=$(url_for "$1")
start_logger "$url"
start_controller "$scenario" "$url"
start_plant "$scenario" "$url" 30
sleep 2
kill -KILL $plant; wait $plant 2>/dev/null || true
sleep 1
start_plant "$scenario" "$url" 2
wait $plant || fail "second plant exited non-zero"
kill -INT $controller; wait $controller || fail "controller exited non-zero"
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
assert p["ticks_on_time"] >= 0.8 * p["ticks"], "the controller did not carry on with the new plant"
assert step < 5e-3, "a joint jumped"
PY
