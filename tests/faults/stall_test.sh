#!/usr/bin/env bash
# A process is stopped (SIGSTOP) for 200 ms and continued, as a VM stall or a debugger would do.
# The plant stopped three times: it skips the lost cycles, takes the command waiting in its
# socket, and does not blame the controller (no watchdog trip). The controller stopped once:
# the plant holds after exactly watchdog / period unanswered states, then resumes.
# Functional (plain asserts, first): the stops start once the controller has control; the
# plant counts its skipped cycles (>= 150 per stop); the stopped controller makes at least one
# hold; every trip shows as a hold in the log, each within watchdog / period + 1 of the
# plant's states after the last answered one (the watchdog counts states, not time); both
# processes exit 0. Timing (timing.py, judged against the stall probe run throughout): no trip
# beyond that one except as many as the machine's own stalls of the controller's CPU.
source "$(dirname "$0")/lib.sh"
scenario=$SRC/scenarios/puma7_kinematic.yaml
url=$(url_for "$1")
start_logger "$url"
start_stall_probe
start_plant "$scenario" "$url" 4
start_controller "$scenario" "$url"
sleep 0.8
wait_for_plant_control granted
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
from stalls import stalls_on, describe
from timing import TimingChecks
timing = TimingChecks(f"{w}/stalls.hist")
stalls = timing.stalls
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
assert 1 <= p["watchdog_trips"], "no hold for the stopped controller"
assert len(holds) == p["watchdog_trips"] and max(h[0] for h in holds) <= 51, \
    "hold later than watchdog / period + 1 states"
timing.check(p["watchdog_trips"] <= 1 + extra,
             f"expected one hold, for the stopped controller only: {p['watchdog_trips']} trips, "
             f"{extra} machine stalls on cpu1")
timing.finish()
PY
