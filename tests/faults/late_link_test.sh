#!/usr/bin/env bash
# Late answers: the controller is alive but its commands arrive late. augtask-link relays
# between the plant's port and the controller's with 0.05 ms of delay and, for the last part of
# every second, 1.5 ms more (a congested link): every command sent in a burst misses its
# deadline, and the plant holds its last target meanwhile.
#  - 120 ms bursts: a late command is no command (the arm is not being controlled), so 50
#    states into each burst the plant brakes, counting the trip as one after late answers (not
#    silence); when the burst ends it resumes with the soft start, without a jump.
#  - 45 ms bursts: no trip; the first command after each gap catches up with the reference that
#    ran on meanwhile, and the plant ramps it with the soft start: no jump either.
source "$(dirname "$0")/lib.sh"
scenario=$SRC/scenarios/puma7_kinematic.yaml
plant_url=$(url_for "$1")
controller_url=$(url_for "$2")
base=$work
run_with_bursts() {  # burst length (ms): a 5.5 s realtime run into $base/<length>
  work=$base/$1
  mkdir -p "$work"
  start_logger "$plant_url"
  start_stall_probe
  "$BUILD/tools/augtask-link" --plant-url "$plant_url" --controller-url "$controller_url" \
    --delay-ms 0.05 --burst-ms 1.5 --burst-len-ms "$1" --burst-every-s 1 > "$work/link.log" 2>&1 &
  link=$!
  start_plant "$scenario" "$plant_url" 5.5
  start_controller "$scenario" "$controller_url"
  finish_run "$scenario"
  kill -TERM $link; wait $link || true
  work=$base
}
run_with_bursts 120
run_with_bursts 45
$PY - "$work" "$(dirname "$0")" <<'PY'
import json, sys
w = sys.argv[1]
sys.path.insert(0, sys.argv[2] + "/../processes")
from stalls import machine_stalls, describe
sys.path.insert(0, sys.argv[2])
from states import plant_states, steps_per_tick

def load(run):
    p = json.load(open(f"{w}/{run}/plant.json"))
    rows = plant_states(f"{w}/{run}/states.csv", session=p["session_id"])
    return p, rows, dict(steps_per_tick(rows)), machine_stalls(f"{w}/{run}/stalls.hist")

def line(name, p, stalls):
    print(f"{name}: ticks {p['ticks']}, on time {p['ticks_on_time']}, misses {p['deadline_misses']}, "
          f"late commands {p['late_commands']}, watchdog trips {p['watchdog_trips']} "
          f"({p['watchdog_trips_late']} after late answers), soft starts after misses "
          f"{p['soft_starts_after_misses']}; {describe(stalls)}")

# 120 ms bursts: one hold each.
p, rows, step_at, stalls = load("120")
holds, resume, start = [], [], None
for a, b in zip(rows, rows[1:]):
    if b["holding"] and not a["holding"]:
        start = b["seq"]
    if a["holding"] and not b["holding"] and start is not None:
        holds.append(b["seq"] - start)
        resume.append(max(step_at.get(s, 0.0) for s in range(b["seq"], b["seq"] + 20)))
line("120 ms bursts", p, stalls)
print(f"  holds {holds} states; largest joint step in the 20 ticks after each resume "
      f"{max(resume, default=0):.2e} rad")
excused = sum(stalls["episodes"])  # a machine stall > 40 ms may add a trip of its own
# The run holds 5 bursts; the controller is up within the first one or before it.
assert 4 <= p["watchdog_trips"] <= 5 + excused, "expected one hold per burst"
assert p["watchdog_trips_late"] >= p["watchdog_trips"] - excused, "a late burst counted as silence"
assert p["late_commands"] >= 100 * p["watchdog_trips"], "late commands were not counted as late"
# Each hold ends with its burst: 120 ms less the 50 before the trip, plus the last late
# packet's 1.55 ms and a tick or two; a machine stall at the burst's end (the probe's longest)
# may delay it by as much.
bound = 120 - 50 + 2 + 2 + max(stalls["max_us"]) / 1e3
assert len(holds) == p["watchdog_trips"] and max(holds) <= bound, f"a hold outlived its burst (> {bound:.0f} states)"
assert max(resume) <= 2e-3, "a joint jumped on resume (> 2 rad/s in the first 20 ticks)"

# 45 ms bursts: gaps shorter than the watchdog, each ended by a soft start.
p, rows, step_at, stalls = load("45")
line("45 ms bursts", p, stalls)
largest = max(step_at.values())
print(f"  largest joint step per tick anywhere {largest:.2e} rad (before the plant ramped "
      f"the end of such gaps: 6.2e-03 rad)")
excused = sum(stalls["episodes"])
assert p["watchdog_trips"] <= excused, "a 45 ms burst of late answers tripped the watchdog"
assert p["soft_starts_after_misses"] >= 4, "the gaps did not end with a soft start"
assert p["deadline_misses"] >= 4 * 40, "the bursts did not make the commands late"
# The same bound as after a watchdog hold (2 rad/s), over the whole run.
assert largest <= 2e-3, "a joint jumped when a gap of late answers ended"
PY
