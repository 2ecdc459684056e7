#!/usr/bin/env bash
# Realtime: a 3 s puma7 run with the PD servo answers >= 95% of states before the next tick and
# has a median state->command round trip below 1 ms.
source "$(dirname "$0")/lib.sh"
scenario=$SRC/scenarios/puma7_artificial.yaml
url=$(url_for "$1")
taskset -c 0 "$BUILD/plant/augtask-plant" --scenario "$scenario" --lcm-url "$url" --mode realtime --servo pd \
  --duration 3 --summary-json "$work/plant.json" --quiet &
plant=$!
taskset -c 1 "$BUILD/controller/augtask-controller" --scenario "$scenario" --lcm-url "$url" --forever \
  --summary-json "$work/controller.json" --quiet &
controller=$!
wait $plant || fail "plant exited non-zero"
kill -INT $controller; wait $controller || true
$PY - "$work/plant.json" "$work/controller.json" <<'PY'
import json, sys
p = json.load(open(sys.argv[1])); c = json.load(open(sys.argv[2]))
engaged = p["ticks_on_time"] + p["deadline_misses"]
share = p["ticks_on_time"] / max(engaged, 1)
print(f"realtime 3 s puma7 pd: ticks {p['ticks']}, on time {p['ticks_on_time']} ({100*share:.2f}%), "
      f"misses {p['deadline_misses']}, skipped {p['skipped_cycles']}, "
      f"rtt p50 {p['rtt_p50_us']} us p99 {p['rtt_p99_us']} us max {p['rtt_max_us']} us, "
      f"wake-up p99 {p['wakeup_p99_ns']/1e3:.0f} us, controller compute p50 {c['compute_p50_ns']/1e3:.1f} us")
assert engaged > 2500, "the controller did not engage"
assert share >= 0.95, f"only {100*share:.2f}% of states answered before the next tick"
assert p["rtt_p50_us"] < 1000, "median round trip >= 1 ms"
PY
