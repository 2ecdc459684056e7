#!/usr/bin/env bash
# The controller drives Drake's simulated iiwa14 (tests/drivers/drake_iiwa_sim.py: pydrake's
# BuildIiwaControl + LcmInterfaceSystem) over real LCM with Drake's iiwa protocol (driver
# drake_iiwa: IIWA_STATUS in, IIWA_COMMAND out, 200 Hz), tool on a circle, orientation held,
# one constraint row (tests/data/scenarios/iiwa14_circle.yaml), for 6 s of arm time.
# Functional (lockstep: the sim publishes the next status once the command answering the last
# one came, so no check depends on the machine's speed): after 0.5 s the tool stays within 2 mm
# / 5 mrad of its reference, by Drake's kinematics of the status positions (check_iiwa_run.py);
# no command outside the driver's limits less its margin; 0 protocol errors; the run logged by
# lcm-logger, converted by augtask-log2csv (IIWA_STATUS and IIWA_COMMAND too) and reported.
# Timing (a second run at Drake's real-time 200 Hz): the status rate and the status-to-command
# latency, printed and judged through TimingChecks (skip on a noisy machine).
# usage: drake_iiwa_test.sh PORT
source "$(dirname "$0")/../processes/lib.sh"
DRAKE_PY=$SRC/.deps/drake/bin/python
[ -x "$DRAKE_PY" ] || fail "$DRAKE_PY: no pydrake (scripts/setup installs drake==1.51.1 into .deps/drake)"
scenario=$SRC/tests/data/scenarios/iiwa14_circle.yaml
urdf=$SRC/tests/data/urdf/iiwa14.urdf
q0=(0.0 0.6 0.0 -1.2 0.0 0.8 0.0)  # the scenario's initial_q
duration=6.0
url=$(url_for "$1")
ctl_args=(--scenario "$scenario" --lcm-url "$url" --no-mlock --rt-priority 0 --cpu -1)

# 1. Lockstep, logged.
lcm-logger -q -f --lcm-url="$url&recv_buf_size=16777216" "$work/log.lcm" > "$work/logger.log" 2>&1 &
logger=$!
"$DRAKE_PY" "$SRC/tests/drivers/drake_iiwa_sim.py" --lcm-url "$url" --urdf "$urdf" --q0 "${q0[@]}" \
  --duration $((${duration%.*} + 3)) --pace lockstep --timeout 3 --report "$work/sim.json" \
  --positions "$work/positions.csv" > "$work/sim.log" 2>&1 &
sim=$!
# Stale-status timeout far above any stall: the sim steps only when answered (lockstep).
"$BUILD/controller/augtask-controller" "${ctl_args[@]}" --status-timeout 10 \
  --summary-json "$work/summary.json" > "$work/controller.log" 2>&1 &
ctl=$!
wait $ctl || fail "controller exited $?: $(tail -5 "$work/controller.log")"
wait $sim || fail "sim exited $?: $(tail -5 "$work/sim.log")"
kill -INT $logger; wait $logger 2>/dev/null || true
cat "$work/sim.log"
grep -E "driver drake_iiwa|finished|max \|e_pos\|" "$work/controller.log"
"$DRAKE_PY" "$SRC/tests/drivers/check_iiwa_run.py" "$urdf" "$work/positions.csv" "$work/sim.json" \
  "$work/summary.json" "$duration" || fail "the run on Drake's iiwa (above)"
"$BUILD/tools/augtask-log2csv" --scenario "$scenario" --log "$work/log.lcm" --csv "$work/run.csv" \
  --states-csv "$work/states.csv" || fail "augtask-log2csv"
rows=$(( $(wc -l < "$work/run.csv") - 1 ))
echo "augtask-log2csv: run.csv has $rows rows (the controller ran $(( ${duration%.*} * 200 )) ticks)"
[ "$rows" -gt 1000 ] || fail "run.csv has $rows rows"
"$BUILD/tools/augtask-report" --scenario "$scenario" --csv "$work/run.csv" > "$work/report.md" ||
  fail "augtask-report: $(cat "$work/report.md")"

# 2. Real time (Drake's realtime rate 1), logged: the status rate and the status-to-command
# latency as a third process (lcm-logger) received them, from augtask-log2csv's CSVs.
lcm-logger -q -f --lcm-url="$url&recv_buf_size=16777216" "$work/log_rt.lcm" > "$work/logger_rt.log" 2>&1 &
logger=$!
start_stall_probe
"$DRAKE_PY" "$SRC/tests/drivers/drake_iiwa_sim.py" --lcm-url "$url" --urdf "$urdf" --q0 "${q0[@]}" \
  --duration 3 --pace realtime --report "$work/sim_rt.json" > "$work/sim_rt.log" 2>&1 &
sim=$!
"$BUILD/controller/augtask-controller" "${ctl_args[@]}" --duration 2 \
  --summary-json "$work/summary_rt.json" > "$work/controller_rt.log" 2>&1 &
ctl=$!
wait $sim || fail "sim (realtime) exited $?: $(tail -5 "$work/sim_rt.log")"
wait $ctl || fail "controller (realtime) exited $?: $(tail -5 "$work/controller_rt.log")"
stop_stall_probe
kill -INT $logger; wait $logger 2>/dev/null || true
cat "$work/sim_rt.log"
"$BUILD/tools/augtask-log2csv" --scenario "$scenario" --log "$work/log_rt.lcm" --csv "$work/run_rt.csv" \
  --states-csv "$work/states_rt.csv" --commands-csv "$work/commands_rt.csv" || fail "augtask-log2csv"
$PY - "$work" <<'PY'
import csv, json, sys
from timing import TimingChecks
w = sys.argv[1]
sim = json.load(open(f"{w}/sim_rt.json"))
summary = json.load(open(f"{w}/summary_rt.json"))
# states: seq = the status utime, utime_wall = the logger's receive time (log_to_csv_iiwa.h)
status_at = {int(r["seq"]): int(r["utime_wall"]) for r in csv.DictReader(open(f"{w}/states_rt.csv"))}
commands = [(int(r["seq_answered"]), int(r["utime_wall"]))
            for r in csv.DictReader(open(f"{w}/commands_rt.csv"))]
times = sorted(status_at.values())
rate = (len(times) - 1) / ((times[-1] - times[0]) * 1e-6)
lat = sorted((t - status_at[u]) * 1e-3 for u, t in commands if u in status_at)
assert len(lat) >= 300, f"only {len(lat)} commands answered a logged status"
p50, p99 = lat[len(lat) // 2], lat[int(0.99 * len(lat))]
print(f"realtime: {len(times)} statuses logged, status rate {rate:.1f} Hz; {len(lat)} commands, "
      f"status-to-command latency (logger receive times) p50 {p50:.2f} ms, p99 {p99:.2f} ms, "
      f"max {lat[-1]:.2f} ms; controller tick compute p99.9 {summary['compute_p999_ns'] / 1e3:.1f} us")
assert sim["protocol_errors"] == 0, f"protocol errors {sim['errors']}"
assert summary["finished"] and summary["iiwa_commands_limited"] == 0
timing = TimingChecks.from_probe(f"{w}/stalls.hist")
timing.check(190 <= rate <= 210, f"status rate {rate:.1f} Hz, not 200 +- 10")
timing.check(p99 <= 2.5, f"latency p99 {p99:.2f} ms > half a period")
timing.finish()
PY
