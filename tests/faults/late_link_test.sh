#!/usr/bin/env bash
# Late answers: the controller is alive but its commands arrive late. augtask-link relays
# between the plant's port and the controller's with 0.05 ms of delay and, for the last 120 ms of
# every second, 1.5 ms more (a congested link): every command sent in a burst misses its
# deadline. A late command is no command (the arm is not being controlled), so 50 states into
# each burst the plant brakes, counting the trip as one after late answers (not silence); when
# the burst ends it resumes with the soft start, without a jump.
source "$(dirname "$0")/lib.sh"
scenario=$SRC/scenarios/puma7_kinematic.yaml
plant_url=$(url_for "$1")
controller_url=$(url_for "$2")
start_logger "$plant_url"
start_stall_probe
"$BUILD/tools/augtask-link" --plant-url "$plant_url" --controller-url "$controller_url" \
  --delay-ms 0.05 --burst-ms 1.5 --burst-len-ms 120 --burst-every-s 1 > "$work/link.log" 2>&1 &
link=$!
start_plant "$scenario" "$plant_url" 5.5
start_controller "$scenario" "$controller_url"
finish_run "$scenario"
kill -TERM $link; wait $link || true
$PY - "$work" "$(dirname "$0")" <<'PY'
import json, sys
w = sys.argv[1]
p = json.load(open(f"{w}/plant.json"))
sys.path.insert(0, sys.argv[2] + "/../processes")
from stalls import machine_stalls, describe
stalls = machine_stalls(f"{w}/stalls.hist")
sys.path.insert(0, sys.argv[2])
from states import plant_states, steps_per_tick
rows = plant_states(f"{w}/states.csv", session=p["session_id"])
step_at = dict(steps_per_tick(rows))
holds, resume, start = [], [], None
for a, b in zip(rows, rows[1:]):
    if b["holding"] and not a["holding"]:
        start = b["seq"]
    if a["holding"] and not b["holding"] and start is not None:
        holds.append(b["seq"] - start)
        resume.append(max(step_at.get(s, 0.0) for s in range(b["seq"], b["seq"] + 20)))
print(f"late link: ticks {p['ticks']}, on time {p['ticks_on_time']}, misses {p['deadline_misses']}, "
      f"late commands {p['late_commands']}, watchdog trips {p['watchdog_trips']} "
      f"({p['watchdog_trips_late']} after late answers); holds {holds} states; largest joint step "
      f"in the 20 ticks after each resume {max(resume, default=0):.2e} rad")
print(describe(stalls))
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
PY
