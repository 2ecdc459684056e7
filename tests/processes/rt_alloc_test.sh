#!/usr/bin/env bash
# The plant's and the controller's 1 kHz loops allocate nothing, in the real binaries over real
# LCM: both run under the alloc_trace preload (every malloc/calloc/realloc/memalign, operator
# new included, counted per 100 ms for the main thread, which is the loop of both, and for the
# others). The run includes the loop's rare events: the controller is stopped for 120 ms, so the
# plant's watchdog holds and resumes and both print through their loop logs. Between 1.5 s
# (set-up, about 0.3 s here, long done) and 3.5 s (before the end of the 4 s run) the loop threads
# must allocate nothing; that the trace saw the set-up's allocations shows it was counting.
# usage: rt_alloc_test.sh PORT [auth] [SERVO]: with "auth", both run with a shared key, so that
# every state and command is signed and verified on the loops (libsodium's crypto_auth); SERVO is
# the plant's --servo (default: the scenario's). With "stream", the run is the live-reference
# example (examples/python/arm7_figure_eight.yaml) with figure_eight.py publishing reference_t
# messages through the steady window, so the controller's reference callback and the stream's
# part of the tick run on the loop too; with "stream" and "auth", figure_eight.py signs them with
# the same key (in Python: hmac + hashlib) and the controller must accept them all.
source "$(dirname "$0")/lib.sh"
auth=() servo_args=() stream=0
scenario=$SRC/scenarios/puma7_kinematic.yaml
for arg in "${@:2}"; do
  if [ "$arg" = stream ]; then
    stream=1
    scenario=$SRC/examples/python/arm7_figure_eight.yaml
  elif [ "$arg" = auth ]; then
    head -c 32 /dev/urandom > "$work/key"; chmod 600 "$work/key"
    auth=(--auth-key "$work/key")
  else
    servo_args=(--servo "$arg")
  fi
done
url=$(url_for "$1")
trace=$BUILD/tests/libaugtask_alloc_trace.so
[ -f "$trace" ] || fail "$trace not built"
LD_PRELOAD=$trace AUGTASK_ALLOC_TRACE=$work/plant_alloc.csv "$BUILD/plant/augtask-plant" \
  --scenario "$scenario" --lcm-url "$url" --mode realtime --duration 4 "${servo_args[@]}" \
  --summary-json "$work/plant.json" "${auth[@]}" > "$work/plant.log" 2>&1 &
plant=$!
LD_PRELOAD=$trace AUGTASK_ALLOC_TRACE=$work/controller_alloc.csv \
  "$BUILD/controller/augtask-controller" --scenario "$scenario" --lcm-url "$url" --forever \
  --summary-json "$work/controller.json" "${auth[@]}" > "$work/controller.log" 2>&1 &
controller=$!
if [ $stream -eq 1 ]; then
  PYTHONPATH="$BUILD/python:$BUILD/lcm" $PY "$SRC/examples/python/figure_eight.py" "$scenario" \
    --build "$BUILD" --lcm-url "$url" --duration 3.5 "${auth[@]}" > "$work/publisher.log" 2>&1 &
fi
sleep 2
kill -STOP $controller; sleep 0.12; kill -CONT $controller
wait $plant || fail "plant exited non-zero: $(cat "$work/plant.log")"
sleep 0.2
kill -INT $controller; wait $controller || fail "controller exited non-zero"
grep -q "watchdog: no valid command" "$work/plant.log" || fail "the plant's watchdog did not trip"
grep -q "resuming" "$work/plant.log" || fail "the plant did not resume"
grep -q "t = 2 s" "$work/controller.log" || fail "no progress line from the controller"
$PY - "$work" $stream <<'PY'
import csv, json, sys
w = sys.argv[1]
p = json.load(open(f"{w}/plant.json"))
assert p["ticks_on_time"] > 3000, "the loop did not run: " + ", ".join(f"{k} {p[k]}" for k in (
    "ticks", "ticks_on_time", "deadline_misses", "ticks_holding", "skipped_cycles", "watchdog_trips",
    "longest_miss_run", "period_max_ns", "wakeup_max_ns"))
if sys.argv[2] == "1":
    c = json.load(open(f"{w}/controller.json"))
    print(f"controller: reference_t accepted {c['reference_accepted']}, rejected {c['reference_rejected']}")
    assert c["reference_accepted"] >= 100, "the stream did not reach the controller"
    assert c["reference_rejected_bad_tag"] == 0, "the controller refused the publisher's tags"
print(f"plant: auth {p['auth']}, commands with a bad tag {p['rejected_bad_tag']}")
bad = []
for name in ("plant", "controller"):
    rows = [{k: int(v) for k, v in r.items()} for r in csv.DictReader(open(f"{w}/{name}_alloc.csv"))]
    def total(col, lo, hi):
        return sum(r[col] for r in rows if lo <= r["t_ms"] < hi)
    steady_main = total("main", 1500, 3500)
    print(f"{name}: loop thread allocations: 0-1.5 s (set-up) {total('main', 0, 1500)}, "
          f"1.5-3.5 s {steady_main}, after {total('main', 3500, 10**9)}; other threads "
          f"(LCM's receiver, the log printer) 1.5-3.5 s {total('other', 1500, 3500)}")
    assert total("main", 0, 1500) > 0, f"{name}: the trace counted nothing (not preloaded?)"
    if steady_main:
        bad.append(f"{name}: {steady_main} allocations on the loop thread at " +
                   ", ".join(f"{r['t_ms']} ms: {r['main']}" for r in rows if 1500 <= r["t_ms"] < 3500 and r["main"]))
assert not bad, "; ".join(bad)
PY
