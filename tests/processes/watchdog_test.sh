#!/usr/bin/env bash
# Watchdog: SIGKILL the controller mid-run; the plant holds within 50 ms + one tick and says so;
# no joint moves more than 1e-3 rad while holding (PD servo); a restarted controller resumes
# without a command jump larger than one tick's normal motion.
# All checks are functional: the hold's onset is counted in the plant's periods (its watchdog
# runs on plant time; the held seq as the plant reports it), the drift and the steps in the
# logged states (between consecutive ones: a state the logger lost under load is no jump; the
# logger has a large receive buffer so that it loses few). Nothing here depends on
# the machine's speed: the run lasts until stopped, and each step waits (bounded) for what the
# logs say: the controller in control for a second of plant time, the hold after the kill, the
# resume and a second of the restarted controller.
source "$(dirname "$0")/lib.sh"
scenario=$SRC/scenarios/puma7_kinematic.yaml
url=$(url_for "$1")
# The run's logger, as scripts/run starts it.
"$BUILD/tools/augtask-logger" --lcm-url "$url" "$work/log.lcm" > "$work/logger.log" 2>&1 &
logger=$!
wait_for_line "$work/logger.log" "^augtask-logger: recording" 10 "augtask-logger start" $logger
"$BUILD/plant/augtask-plant" --scenario "$scenario" --lcm-url "$url" --mode realtime --servo pd \
  --forever --summary-json "$work/plant.json" > "$work/plant.log" &
plant=$!
"$BUILD/controller/augtask-controller" --scenario "$scenario" --lcm-url "$url" --forever \
  > "$work/controller1.log" &
controller=$!
wait_for_line "$work/controller1.log" "t = 1 s" 30 "a second of the first controller" $controller
# (Counted: a loaded machine may have made the plant hold and resume already.)
holds=$(grep -c "watchdog: no valid command" "$work/plant.log" || true)
resumes=$(grep -c "resuming" "$work/plant.log" || true)
kill_us=$($PY -c 'import time; print(int(time.monotonic() * 1e6))')  # the plant's clock
kill -KILL $controller
wait_for_line "$work/plant.log" "watchdog: no valid command" 10 "the plant's hold" $plant $((holds + 1))
sleep 1.0  # a second of holding, for the drift
"$BUILD/controller/augtask-controller" --scenario "$scenario" --lcm-url "$url" --forever \
  > "$work/controller2.log" &
controller=$!
wait_for_line "$work/plant.log" "resuming" 30 "the plant's resume" $plant $((resumes + 1))
wait_for_line "$work/controller2.log" "t = 1 s" 30 "a second of the restarted controller" $controller
kill -INT $plant; wait $plant || fail "plant exited non-zero"
kill -INT $controller; wait $controller || true
sleep 0.2; kill -INT $logger; wait $logger || fail "augtask-logger exited $?: $(tail -2 "$work/logger.log")"
"$BUILD/tools/augtask-log2csv" --scenario "$scenario" --log "$work/log.lcm" --csv "$work/run.csv" \
  --states-csv "$work/states.csv" --commands-csv "$work/commands.csv" > /dev/null
grep -q "watchdog: no valid command" "$work/plant.log" || fail "plant did not report the hold"
grep -q "resuming" "$work/plant.log" || fail "plant did not report resuming"
$PY - "$work/states.csv" "$work/plant.json" "$work/commands.csv" $kill_us "$work/plant.log" <<'PY'
import csv, json, re, sys
rows = list(csv.DictReader(open(sys.argv[1])))
p = json.load(open(sys.argv[2]))
cmds = [(int(r["utime_wall"]), int(r["seq_answered"])) for r in csv.DictReader(open(sys.argv[3]))]
cmd_wall = [t for t, _ in cmds]
n = sum(1 for k in rows[0] if k.startswith("q"))
wall = [int(r["utime_wall"]) for r in rows]
hold = [int(r["holding"]) for r in rows]
q = [[float(r[f"q{j+1}"]) for j in range(n)] for r in rows]
# First engaged (not holding) tick, then the hold that follows the kill.
start = hold.index(0)
h0 = next(k for k in range(start, len(rows)) if hold[k] and wall[k] >= int(sys.argv[4]))
h1 = h0 + hold[h0:].index(0)
# The hold must begin within 50 ms + one tick of the last command the killed controller sent:
# counted in the plant's periods (the watchdog runs on plant time, so a stall of the plant
# itself does not count), and shown in wall time (both stamps are CLOCK_MONOTONIC here).
last_cmd = max(w for w in cmd_wall if w < wall[h0])
onset_ms = (wall[h0] - last_cmd) / 1e3
seq = [int(r["seq"]) for r in rows]
# The first held state from the plant's report (it holds in the step of seq N, so state N + 1
# is the first held one), not from the log, which may have lost it.
held_seq = 1 + max(int(m) for m in re.findall(r"watchdog: .* holding at seq (\d+)",
                                              open(sys.argv[5]).read()) if int(m) < seq[h0])
onset_ticks = held_seq - max(s for t, s in cmds if t < wall[h0])
drift = max(abs(q[k][j] - q[h0][j]) for k in range(h0, h1) for j in range(n))
# One tick's motion: between consecutive states only (a state the logger lost is no jump).
def steps(ks):
    return [max(abs(q[k][j] - q[k-1][j]) for j in range(n)) for k in ks if seq[k] == seq[k-1] + 1]
steps_before = steps(range(start + 1, h0))
steps_after = steps(range(h1, min(h1 + 200, len(q))))
print(f"watchdog: hold {onset_ticks} states ({onset_ms:.1f} ms) after the last command; drift while holding {drift:.2e} rad; "
      f"largest step after resume {max(steps_after):.2e} rad vs {max(steps_before):.2e} before; "
      f"trips {p['watchdog_trips']}")
assert p["watchdog_trips"] >= 1
assert onset_ticks <= 50 + 1, f"hold began {onset_ticks} states after the last command (> 50 + 1)"
assert drift <= 1e-3, f"joint moved {drift} rad while holding"
assert max(steps_after) <= max(1.5 * max(steps_before), 1e-4), "command jumped on resume"
PY
