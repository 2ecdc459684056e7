#!/usr/bin/env bash
# Resources: the run directory's disk is full, or read-only. The logger and the renderer say so;
# the control loop is unaffected.
# Functional (plain asserts, first): the controller takes control while the logger's disk is
# full; plant and controller exit 0; the logger (augtask-logger, as scripts/run starts it) says
# the disk is full and exits 1, its log ending at its last whole event (augtask-log2csv reads
# it); the renderer fails with
# a message on a full disk and on a read-only folder, and scripts/run refuses a read-only one.
# Timing (timing.py, judged against the stall probe run through the loop, checked last): >= 95%
# of engaged ticks on time, and no watchdog trip beyond the machine's own stalls of the
# controller's CPU.
source "$(dirname "$0")/lib.sh"
scenario=$SRC/scenarios/puma7_kinematic.yaml
url=$(url_for "$1")
full=$work/full
mount_small_tmpfs "$full" 200k
trap 'kill $(jobs -p) 2>/dev/null || true; umount "$full" "$work/ro" 2>/dev/null || true; [ -n "${KEEP_WORK:-}" ] || rm -rf "$work"' EXIT
# Disk full under the logger while the loop runs.
"$BUILD/tools/augtask-logger" --lcm-url "$url" "$full/log.lcm" > "$work/logger.log" 2>&1 & logger=$!
start_stall_probe
wait_for_line "$work/logger.log" "^augtask-logger: recording" 10 "augtask-logger start" $logger
start_plant "$scenario" "$url" 3
start_controller "$scenario" "$url"
wait_for_plant_control granted
wait $plant || fail "plant exited non-zero"
kill -INT $controller; wait $controller || fail "controller exited non-zero"
stop_stall_probe
kill -INT $logger 2>/dev/null || true
rc=0; wait $logger || rc=$?
[ $rc = 1 ] || fail "augtask-logger exited $rc on a full disk, not 1: $(cat "$work/logger.log")"
grep -q "error: $full/log.lcm: error while writing the LCM log at byte [0-9]*: No space left on device" \
  "$work/logger.log" || fail "the logger did not say the disk is full: $(cat "$work/logger.log")"
echo "logger said: $(grep "augtask-logger: error:" "$work/logger.log")"
"$BUILD/tools/augtask-log2csv" --scenario "$scenario" --log "$full/log.lcm" --csv "$work/full_run.csv" \
  > "$work/log2csv.log" || fail "the full disk's log is not a well-formed LCM log"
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
# Timing last, after every functional check.
$PY - "$work/plant.json" "$work/stalls.hist" <<'PY'
import json, sys
from stalls import stalls_on, describe
from timing import TimingChecks
p = json.load(open(sys.argv[1]))
timing = TimingChecks(sys.argv[2])
stalls = timing.stalls
share = p["ticks_on_time"] / max(p["ticks_on_time"] + p["deadline_misses"], 1)
print(f"disk full: plant on time {100*share:.2f}%, watchdog trips {p['watchdog_trips']}")
print(describe(stalls))
# A trip is the disk's fault unless the machine itself stopped the controller's CPU as long.
timing.check(share >= 0.95, f"the full disk disturbed the loop: {100 * share:.2f}% of engaged "
             f"ticks on time ({p['deadline_misses']} misses), < 95%")
timing.check(p["watchdog_trips"] <= stalls_on(stalls, 1),
             f"the full disk disturbed the loop: {p['watchdog_trips']} watchdog trips, "
             f"{stalls_on(stalls, 1)} machine stalls on cpu1")
timing.finish()
PY
