#!/usr/bin/env bash
# Resources: the run directory's disk is full, or read-only. The logger and the renderer say so;
# the control loop is unaffected.
source "$(dirname "$0")/lib.sh"
scenario=$SRC/scenarios/puma7_kinematic.yaml
url=$(url_for "$1")
full=$work/full
mkdir -p "$full"
if ! mount -t tmpfs -o size=200k tmpfs "$full" 2> /dev/null; then
  echo "SKIP: cannot mount a small tmpfs here (needs root outside a restricted container)"
  exit 0
fi
trap 'kill $(jobs -p) 2>/dev/null || true; umount "$full" "$work/ro" 2>/dev/null || true; [ -n "${KEEP_WORK:-}" ] || rm -rf "$work"' EXIT
# Disk full under the logger while the loop runs.
lcm-logger -f --lcm-url="$url" --channel="augtask/.*" "$full/log.lcm" > "$work/logger.log" 2>&1 & logger=$!
start_stall_probe
sleep 0.3
start_plant "$scenario" "$url" 3
start_controller "$scenario" "$url"
wait $plant || fail "plant exited non-zero"
kill -INT $controller; wait $controller || fail "controller exited non-zero"
stop_stall_probe
kill -INT $logger 2>/dev/null || true; wait $logger 2>/dev/null || true
grep -qiE "space|error|fail" "$work/logger.log" || fail "the logger did not say the disk is full: $(cat "$work/logger.log")"
$PY - "$work/plant.json" "$(dirname "$0")/../processes" "$work/stalls.hist" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
sys.path.insert(0, sys.argv[2])
from stalls import machine_stalls, stalls_on, describe
stalls = machine_stalls(sys.argv[3])
share = p["ticks_on_time"] / max(p["ticks_on_time"] + p["deadline_misses"], 1)
print(f"disk full: plant on time {100*share:.2f}%, watchdog trips {p['watchdog_trips']}")
print(describe(stalls))
# A trip is the disk's fault unless the machine itself stopped the controller's CPU as long.
assert share >= 0.95 and p["watchdog_trips"] <= stalls_on(stalls, 1), "the full disk disturbed the loop"
PY
echo "logger said: $(grep -iE "space|error|fail" "$work/logger.log" | head -1)"
# The renderer into a full disk and into a read-only folder: a clear message, non-zero exit.
"$BUILD/tests/render/augtask-render-test-log" --scenario "$scenario" --out "$work/small.lcm" --duration 2 > /dev/null
dd if=/dev/zero of="$full/filler" bs=1k count=1000 2> /dev/null || true
if out=$("$BUILD/render/augtask-render" --scenario "$scenario" --log "$work/small.lcm" --out "$full/render" --quiet 2>&1); then
  fail "render succeeded on a full disk"
fi
echo "render, disk full: $(tail -1 <<< "$out")"
mkdir -p "$work/ro"; mount -t tmpfs -o size=1m,ro tmpfs "$work/ro"
if out=$("$BUILD/render/augtask-render" --scenario "$scenario" --log "$work/small.lcm" --out "$work/ro/render" --quiet 2>&1); then
  umount "$work/ro"; fail "render succeeded on a read-only folder"
fi
echo "render, read-only: $(tail -1 <<< "$out")"
if out=$("$SRC/scripts/run" "$scenario" --out "$work/ro/run" --no-render 2>&1); then
  umount "$work/ro"; fail "scripts/run started on a read-only folder"
fi
umount "$work/ro"
echo "scripts/run, read-only: $(tail -1 <<< "$out")"
