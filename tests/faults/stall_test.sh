#!/usr/bin/env bash
# A process is stopped (SIGSTOP) for 200 ms and continued, as a VM stall or a debugger would do.
# The plant stopped three times: it skips the lost cycles, takes the command waiting in its
# socket, and does not blame the controller (no watchdog trip). The controller stopped once:
# the plant holds after exactly watchdog / period unanswered states, then resumes.
source "$(dirname "$0")/lib.sh"
scenario=$SRC/scenarios/puma7_kinematic.yaml
url=$(url_for "$1")
start_logger "$url"
start_stall_probe
start_plant "$scenario" "$url" 4
start_controller "$scenario" "$url"
sleep 0.8
for _ in 1 2 3; do
  kill -STOP $plant; sleep 0.2; kill -CONT $plant; sleep 0.4
done
kill -STOP $controller; sleep 0.2; kill -CONT $controller
finish_run "$scenario"
$PY - "$work" "$(dirname "$0")" <<'PY'
import csv, json, sys
w = sys.argv[1]
sys.path.insert(0, sys.argv[2])
from states import plant_states
sys.path.insert(0, sys.argv[2] + "/../processes")
from stalls import machine_stalls, stalls_on, describe
stalls = machine_stalls(f"{w}/stalls.hist")
p = json.load(open(f"{w}/plant.json"))
rows = plant_states(f"{w}/states.csv", session=p["session_id"])
cmds = sorted((int(r["utime_wall"]), int(r["seq_answered"])) for r in csv.DictReader(open(f"{w}/commands.csv")))
# Each hold: states from the last command the plant could have applied to the first holding one.
holds = []
for a, b in zip(rows, rows[1:]):
    if b["holding"] and not a["holding"]:
        answered = [s for t, s in cmds if t < b["wall"] and s < b["seq"]]
        holds.append((b["seq"] - max(answered), (b["wall"] - max(t for t, s in cmds if t < b["wall"])) / 1e3))
print(f"stalls: plant skipped {p['skipped_cycles']} cycles, watchdog trips {p['watchdog_trips']}; "
      f"holds (states after the last answered one, ms after the last command): {holds}")
assert p["skipped_cycles"] >= 3 * 150, "the plant did not notice its own stops"
print(describe(stalls))
# One hold for the stopped controller; any other only if the machine stopped the controller's CPU.
extra = stalls_on(stalls, 1)
assert 1 <= p["watchdog_trips"] <= 1 + extra, "expected one hold, for the stopped controller only"
assert len(holds) == p["watchdog_trips"] and max(h[0] for h in holds) <= 51, \
    "hold later than watchdog / period + 1 states"
PY
