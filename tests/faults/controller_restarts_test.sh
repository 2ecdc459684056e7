#!/usr/bin/env bash
# The controller is SIGKILLed and restarted 10 times at random moments: every time the plant
# holds within the watchdog time (+ one tick), the arm does not drift while holding (brakes),
# and every resume starts smoothly (no step above 2e-3 rad, i.e. 2 rad/s, in its first 20 ticks).
# Functional (plain asserts, first): each controller is killed only once it has control, and
# the next one starts only once the plant held (released control), so every kill is a hold:
# at least 10 watchdog trips; each hold within watchdog / period + 1 of the plant's states
# after the last command it accepted (the watchdog counts states, not time); no drift while braked; a
# resume after every restart, none with a jump; the plant exits 0. Timing (timing.py, judged
# against the stall probe run throughout): each hold within watchdog / period + 1 states of the
# last command sent; no trip beyond the 10 kills (an extra one can only come from lateness).
source "$(dirname "$0")/lib.sh"
scenario=$SRC/scenarios/puma7_kinematic.yaml
url=$(url_for "$1")
start_logger "$url"
start_stall_probe
start_plant "$scenario" "$url" 12 --servo pd
RANDOM=42
for i in $(seq 10); do
  start_controller "$scenario" "$url"
  sleep "0.$((3 + RANDOM % 5))"
  wait_for_plant_control granted  # at once, unless the machine was too slow to start it
  kill -KILL $controller; wait $controller 2>/dev/null || true
  sleep "0.$((1 + RANDOM % 3))"
  wait_for_plant_control released  # the hold came: the next controller is not refused
done
wait $plant || fail "plant exited non-zero"
stop_stall_probe
stop_logger
to_csv "$scenario"
$PY - "$work" "$(dirname "$0")" <<'PY'
import csv, json, sys
w = sys.argv[1]
p = json.load(open(f"{w}/plant.json"))
sys.path.insert(0, sys.argv[2])
from states import plant_states, steps_per_tick
rows = plant_states(f"{w}/states.csv", session=p["session_id"])
cmds = sorted((int(r["utime_wall"]), int(r["seq_answered"])) for r in csv.DictReader(open(f"{w}/commands.csv")))
cmd_wall = [t for t, _ in cmds]
step_at = dict(steps_per_tick(rows))
import bisect
onsets, onset_ticks, drift, resume = [], [], 0.0, []
for a, b in zip(rows, rows[1:]):
    if b["holding"] and not a["holding"]:
        i = bisect.bisect_left(cmd_wall, b["wall"])  # commands sent before the first holding state
        onsets.append((b["wall"] - cmd_wall[i - 1]) / 1e3)
        onset_ticks.append(b["seq"] - max(s for _, s in cmds[:i]))
    if a["holding"] and not b["holding"]:  # released: the next 20 ticks must start smoothly
        resume.append(max(step_at.get(s, 0.0) for s in range(b["seq"], b["seq"] + 20)))
    if a["holding"] and b["holding"]:
        drift = max(drift, step_at[b["seq"]])
steps = list(step_at.values())
print(f"controller restarts: {p['watchdog_trips']} watchdog holds, onset after the last command "
      f"max {max(onset_ticks)} states ({max(onsets):.1f} ms); largest joint step in the 20 ticks after each resume {max(resume):.2e} rad "
      f"(largest anywhere {max(steps):.2e}); drift per tick while holding {drift:.1e} rad")
assert p["watchdog_trips"] >= 10, f"{p['watchdog_trips']} holds for 10 kills"
# The watchdog counts the plant's own periods from the last command it accepted (a stall of the
# plant is not the controller's). A command that came after its tick was refused as late
# (late_commands), so the watchdog ran from an earlier one: each late command excuses one state.
late = p["late_commands"]
assert max(onset_ticks) <= 50 + 1 + late, \
    f"hold {max(onset_ticks)} states after the last command ({late} late): watchdog / period + 1"
assert drift <= 1e-9, "joints moved while braked"
assert len(resume) >= 10, "the arm did not resume after every restart"
assert max(resume) <= 2e-3, "a joint jumped on resume (> 2 rad/s in the first 20 ticks)"
from stalls import describe
from timing import TimingChecks
timing = TimingChecks(f"{w}/stalls.hist")
print(describe(timing.stalls))
# Timing: a trip beyond the kills is a live controller's answers missing for 50 ms: lateness.
timing.check(max(onset_ticks) <= 50 + 1, f"hold {max(onset_ticks)} states after the last "
             f"command sent: its last commands came too late ({late} late in the run)")
timing.check(p["watchdog_trips"] == 10, f"{p['watchdog_trips']} holds for 10 kills: "
             f"{p['watchdog_trips'] - 10} with a live controller")
timing.finish()
PY
