#!/usr/bin/env bash
# The controller drives Drake's simulated iiwa14 (tests/drivers/drake_iiwa_sim.py: pydrake's
# BuildIiwaControl + LcmInterfaceSystem) over real LCM with Drake's iiwa protocol (driver
# drake_iiwa: IIWA_STATUS in, IIWA_COMMAND out, 200 Hz), tool on a circle, orientation held,
# one constraint row (tests/data/scenarios/iiwa14_circle.yaml), for 6 s of arm time.
# Functional (lockstep: the sim publishes the next status once the command answering the last
# one came, so no check depends on the machine's speed): after 0.5 s the tool stays within 2 mm
# / 5 mrad of its reference, by Drake's kinematics of the status positions (check_iiwa_run.py);
# no command outside the driver's limits less its margin; 0 protocol errors; the run logged by
# augtask-logger, converted by augtask-log2csv (IIWA_STATUS and IIWA_COMMAND too), reported and
# rendered (a few frames).
# Timing (a second run at Drake's real-time 200 Hz, logged): the status rate (the sim's, printed)
# and the status-to-command latency (judged through TimingChecks: skip on a noisy machine); one
# command per status (functional).
# usage: drake_iiwa_test.sh PORT
source "$(dirname "$0")/../processes/lib.sh"
DRAKE_PY=$SRC/.deps/drake/bin/python
[ -x "$DRAKE_PY" ] || fail "$DRAKE_PY: no pydrake (scripts/setup installs drake==1.51.1 into .deps/drake)"
scenario=$SRC/tests/data/scenarios/iiwa14_circle.yaml
urdf=$SRC/tests/data/urdf/iiwa14.urdf
# The scenario's initial_q (the sim starts there) and duration (s of ticks the controller runs).
read -r -a q0 <<< "$("$DRAKE_PY" -c 'import sys, yaml; print(*yaml.safe_load(open(sys.argv[1]))["initial_q"])' "$scenario")"
duration=$("$DRAKE_PY" -c 'import sys, yaml; print(float(yaml.safe_load(open(sys.argv[1]))["duration"]))' "$scenario")
url=$(url_for "$1")
ctl_args=(--scenario "$scenario" --lcm-url "$url" --no-mlock --rt-priority 0 --cpu -1)

# 1. Lockstep, logged.
# The logger as docs/real-arm.md starts it: the run's channels and the driver's two.
start_iiwa_logger() {  # log name
  "$BUILD/tools/augtask-logger" --lcm-url "$url" --channel-prefix augtask/ --channel IIWA_STATUS \
    --channel IIWA_COMMAND "$work/$1.lcm" > "$work/$2.log" 2>&1 &
  logger=$!
  wait_for_line "$work/$2.log" "^augtask-logger: recording 7 channels" 10 "augtask-logger start" $logger
}
start_iiwa_logger log logger
"$DRAKE_PY" "$SRC/tests/drivers/drake_iiwa_sim.py" --lcm-url "$url" --urdf "$urdf" --q0 "${q0[@]}" \
  --duration $((${duration%.*} + 3)) --pace lockstep --timeout 3 --report "$work/sim.json" \
  --positions "$work/positions.csv" > "$work/sim.log" 2>&1 &
sim=$!
# Stale-status timeout far above any stall: the sim steps only when answered (lockstep). Under
# the allocation trace (tests/common/alloc_trace.cc: the main thread's allocations per 100 ms).
trace=$BUILD/tests/libaugtask_alloc_trace.so
[ -f "$trace" ] || fail "$trace not built"
LD_PRELOAD=$trace AUGTASK_ALLOC_TRACE=$work/alloc.csv \
  "$BUILD/controller/augtask-controller" "${ctl_args[@]}" --status-timeout 10 \
  --summary-json "$work/summary.json" > "$work/controller.log" 2>&1 &
ctl=$!
# Its start on CLOCK_MONOTONIC (the trace's buckets count from it; the sim's times are on it).
$PY -c 'import os, sys, time
t = int(open(f"/proc/{sys.argv[1]}/stat").read().rsplit(")", 1)[1].split()[19]) / os.sysconf("SC_CLK_TCK")
print(t - (time.clock_gettime(time.CLOCK_BOOTTIME) - time.monotonic()))' $ctl > "$work/ctl_start" ||
  fail "no start time of the controller"
wait $ctl || fail "controller exited $?: $(tail -5 "$work/controller.log")"
wait $sim || fail "sim exited $?: $(tail -5 "$work/sim.log")"
kill -INT $logger; wait $logger 2>/dev/null || true
cat "$work/sim.log"
grep -E "driver drake_iiwa|finished|max \|e_pos\|" "$work/controller.log"
"$DRAKE_PY" "$SRC/tests/drivers/check_iiwa_run.py" "$scenario" "$urdf" "$work/positions.csv" "$work/sim.json" \
  "$work/summary.json" "$duration" || fail "the run on Drake's iiwa (above)"
# No allocation on the loop: the main thread's 100 ms buckets (from the controller's start)
# that lie wholly inside the answering (the sim's first to last answer, CLOCK_MONOTONIC, less
# 0.1 s either side for the start time's 10 ms resolution) must all be empty.
$PY - "$work/alloc.csv" "$work/sim.json" "$work/ctl_start" <<'PY' || fail "the controller's loop allocated"
import csv, json, sys
main = [int(r["main"]) for r in csv.DictReader(open(sys.argv[1]))]
sim = json.load(open(sys.argv[2]))
start = float(open(sys.argv[3]).read())
lo, hi = sim["first_answer_mono"] - start + 0.1, sim["last_answer_mono"] - start - 0.1
inside = [b for b in range(len(main)) if b * 0.1 >= lo and (b + 1) * 0.1 <= hi]
loop = sum(main[b] for b in inside)
print(f"allocations: main thread {loop} in the {len(inside)} buckets ({len(inside) / 10:.1f} s) "
      f"inside the answering ({hi - lo + 0.2:.2f} s), {sum(main)} in the whole run (set-up, exit)")
assert sum(main) > 0, "the trace counted nothing"
assert len(inside) >= 3, "the answering was too short to judge"
assert loop == 0, f"{loop} allocations on the loop: {[(b, main[b]) for b in inside if main[b]]}"
PY
"$BUILD/tools/augtask-log2csv" --scenario "$scenario" --log "$work/log.lcm" --csv "$work/run.csv" \
  --states-csv "$work/states.csv" || fail "augtask-log2csv"
# Every tick's row (the logger is a third process on UDP: a busy machine may cost it a datagram
# or two, so 95 % at least; scripts/run re-runs a lockstep run instead).
rows=$(( $(wc -l < "$work/run.csv") - 1 ))
ticks=$($PY -c 'import json, sys; print(json.load(open(sys.argv[1]))["ticks"])' "$work/summary.json")
echo "augtask-log2csv: run.csv has $rows rows; the controller ran $ticks ticks"
[ $((rows * 100)) -ge $((ticks * 95)) ] || fail "run.csv has $rows rows of $ticks ticks"
"$BUILD/tools/augtask-report" --scenario "$scenario" --csv "$work/run.csv" > "$work/report.md" ||
  fail "augtask-report: $(cat "$work/report.md")"
# Rendered like any run (the renderer reads IIWA_STATUS for this driver): a few small frames.
"$BUILD/render/augtask-render" --scenario "$scenario" --log "$work/log.lcm" --out "$work/render" \
  --fps 2 --width 160 --height 120 --workers 1 --quiet > "$work/render.log" 2>&1 ||
  fail "augtask-render: $(tail -3 "$work/render.log")"
frames=$(ls "$work/render/frames" | wc -l)
echo "augtask-render: $frames frames of the logged run"
[ "$frames" -ge 12 ] || fail "augtask-render made $frames frames"

# 2. Real time (Drake's realtime rate 1), logged: the status rate and the status-to-command
# latency as a third process (augtask-logger) received them, from augtask-log2csv's CSVs.
start_iiwa_logger log_rt logger_rt
start_stall_probe
# The controller as a real-time process (SCHED_FIFO 80 on CPU 1, the defaults), as the stall
# probe that judges its latency is: a SCHED_OTHER controller waits behind whatever else the
# machine runs, which no priority-99 baseline measures. Up before the sim starts (a loaded
# machine may take a while to start it; the sim's 3 s then cover its 0.3 s guard and 2 s).
"$BUILD/controller/augtask-controller" --scenario "$scenario" --lcm-url "$url" --no-mlock --duration 2 \
  --summary-json "$work/summary_rt.json" > "$work/controller_rt.log" 2>&1 &
ctl=$!
wait_for_line "$work/controller_rt.log" "waiting for" 60 "controller (realtime) start" $ctl
"$DRAKE_PY" "$SRC/tests/drivers/drake_iiwa_sim.py" --lcm-url "$url" --urdf "$urdf" --q0 "${q0[@]}" \
  --duration 3 --pace realtime --report "$work/sim_rt.json" > "$work/sim_rt.log" 2>&1 &
sim=$!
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
assert lat, "no command answered a logged status"
p50, p99 = lat[len(lat) // 2], lat[int(0.99 * len(lat))]
print(f"realtime: {len(times)} statuses logged, status rate {rate:.1f} Hz; {len(lat)} commands, "
      f"status-to-command latency (logger receive times) p50 {p50:.2f} ms, p99 {p99:.2f} ms, "
      f"max {lat[-1]:.2f} ms; controller tick compute p99.9 {summary['compute_p999_ns'] / 1e3:.1f} us")
assert sim["protocol_errors"] == 0, f"protocol errors {sim['errors']}"
assert summary["finished"] and summary["iiwa_commands_limited"] == 0
# Never two commands for one status (functional). One command for every status, each in the
# log, depends on the machine keeping up (a status superseded before the controller drained
# it, a datagram the logger lost): judged as timing. The rate is the sim's own: printed.
answered = sorted(u for u, _ in commands)
assert len(set(answered)) == len(answered), "two commands answer one status"
timing = TimingChecks.from_probe(f"{w}/stalls.hist")
missing = [u for u in answered if u not in status_at]
timing.check(len(missing) <= timing.misses_allowed(),
             f"{len(missing)} answered statuses missing from the logger's log")
span = [u for u in status_at if answered[0] <= u <= answered[-1]]
# A status goes unanswered when the controller (or the logger) was held off for a status period:
# no more of them than the probe's own late wake-ups in this run.
unanswered = len(span) - len(answered)
timing.check(unanswered <= timing.misses_allowed(),
             f"{len(span)} statuses, {len(answered)} answered: {unanswered} unanswered > "
             f"{timing.misses_allowed()} late wake-ups of the probe")
timing.check(len(lat) >= 300, f"only {len(lat)} commands answered a logged status")
timing.check(p99 <= 2.5, f"latency p99 {p99:.2f} ms > half a period")
timing.finish()
PY
