#!/usr/bin/env bash
# The controller is SIGKILLed and restarted 10 times at random moments: every time the plant
# holds within the watchdog time (+ one tick), the arm does not drift while holding (brakes),
# and every resume starts smoothly (no step above 2e-3 rad, i.e. 2 rad/s, in its first 20 ticks).
source "$(dirname "$0")/lib.sh"
scenario=$SRC/scenarios/puma7_kinematic.yaml
url=$(url_for "$1")
start_logger "$url"
start_plant "$scenario" "$url" 12 --servo pd
RANDOM=42
for i in $(seq 10); do
  start_controller "$scenario" "$url"
  sleep "0.$((3 + RANDOM % 5))"
  kill -KILL $controller; wait $controller 2>/dev/null || true
  sleep "0.$((1 + RANDOM % 3))"
done
wait $plant || fail "plant exited non-zero"
stop_logger
to_csv "$scenario"
$PY - "$work" <<'PY'
import csv, json, sys
w = sys.argv[1]
p = json.load(open(f"{w}/plant.json"))
rows = list(csv.DictReader(open(f"{w}/states.csv")))
cmd_wall = sorted(int(r["utime_wall"]) for r in csv.DictReader(open(f"{w}/commands.csv")))
wall = [int(r["utime_wall"]) for r in rows]; hold = [int(r["holding"]) for r in rows]
q = [[float(r[f"q{j+1}"]) for j in range(7)] for r in rows]
onsets, drift, steps, resume = [], 0.0, [], []
import bisect
for k in range(1, len(rows)):
    steps.append(max(abs(a - b) for a, b in zip(q[k], q[k-1])))
    if hold[k] and not hold[k-1]:
        last = cmd_wall[bisect.bisect_left(cmd_wall, wall[k]) - 1]
        onsets.append((wall[k] - last) / 1e3)
    if hold[k-1] and not hold[k]:  # released: the next 20 ticks must start smoothly
        resume.append(max(max(abs(a - b) for a, b in zip(q[i], q[i-1])) for i in range(k, min(k + 20, len(q)))))
    if hold[k] and hold[k-1]:
        drift = max(drift, max(abs(a - b) for a, b in zip(q[k], q[k-1])))
print(f"controller restarts: {p['watchdog_trips']} watchdog holds, onset after the last command "
      f"max {max(onsets):.1f} ms; largest joint step in the 20 ticks after each resume {max(resume):.2e} rad "
      f"(largest anywhere {max(steps):.2e}); drift per tick while holding {drift:.1e} rad")
assert p["watchdog_trips"] == 10, f"{p['watchdog_trips']} holds for 10 kills"
assert max(onsets) <= 50 + 1 + 2, "hold later than the watchdog time + one tick"
assert drift <= 1e-9, "joints moved while braked"
assert len(resume) >= 10, "the arm did not resume after every restart"
assert max(resume) <= 2e-3, "a joint jumped on resume (> 2 rad/s in the first 20 ticks)"
PY
