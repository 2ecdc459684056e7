#!/usr/bin/env bash
# Realtime: a 3 s puma7 run with the PD servo. Functional: the controller engages (answers
# states throughout). Timing, judged against the machine's own baseline in the same run (lib.sh's
# stall probe, timing.py): >= 95% of states answered before the next tick and a median
# state->command round trip below 1 ms; skipped (77), with the baseline, on a machine too noisy
# to hold them. AUGTASK_TEST_LATE_LOOP=1 makes the controller late on purpose (lib.sh).
source "$(dirname "$0")/lib.sh"
scenario=$SRC/scenarios/puma7_artificial.yaml
url=$(url_for "$1")
start_stall_probe
taskset -c 0 "$BUILD/plant/augtask-plant" --scenario "$scenario" --lcm-url "$url" --mode realtime --servo pd \
  --duration 3 --summary-json "$work/plant.json" --quiet &
plant=$!
taskset -c 1 "$BUILD/controller/augtask-controller" --scenario "$scenario" --lcm-url "$url" --forever \
  --summary-json "$work/controller.json" --quiet &
controller=$!
make_late_if_asked $controller
wait $plant || fail "plant exited non-zero"
kill -INT $controller; wait $controller || true
stop_stall_probe
$PY - "$work/plant.json" "$work/controller.json" "$work/stalls.hist" <<'PY'
import json, sys
from timing import TimingChecks
p = json.load(open(sys.argv[1])); c = json.load(open(sys.argv[2]))
engaged = p["ticks_on_time"] + p["deadline_misses"]
share = p["ticks_on_time"] / max(engaged, 1)
print(f"realtime 3 s puma7 pd: ticks {p['ticks']}, on time {p['ticks_on_time']} ({100*share:.2f}%), "
      f"misses {p['deadline_misses']}, skipped {p['skipped_cycles']}, "
      f"rtt p50 {p['rtt_p50_us']} us p99 {p['rtt_p99_us']} us max {p['rtt_max_us']} us, "
      f"wake-up p99 {p['wakeup_p99_ns']/1e3:.0f} us, controller compute p50 {c['compute_p50_ns']/1e3:.1f} us")
# Functional: the loop ran with the controller in it (a tick is engaged once a command came; how
# soon the controller was up, on a loaded machine, is timing below), and every state of the
# engaged ticks was acted on or superseded by a newer one before the controller got to it (the
# controller reads the socket itself: after a stall it acts on the newest, states_skipped).
assert engaged >= 1000, f"the controller did not engage: {engaged} engaged ticks of {p['ticks']}"
assert c["ticks"] + c["states_skipped"] >= 0.95 * engaged, \
    f"the controller ticked only {c['ticks']} times (+ {c['states_skipped']} superseded) in {engaged} engaged ticks"
timing = TimingChecks(sys.argv[3])
timing.check(engaged > 2500, f"the controller engaged for only {engaged} of {p['ticks']} ticks")
timing.check(share >= 0.95, f"only {100*share:.2f}% of states answered before the next tick")
timing.check(p["rtt_p50_us"] < 1000, f"median round trip {p['rtt_p50_us']} us >= 1 ms")
timing.finish()
PY
