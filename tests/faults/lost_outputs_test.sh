#!/usr/bin/env bash
# Nothing lost silently (issue 24): on a full disk (a 64 kB tmpfs, filled) the plant's summary
# and histograms and the controller's summary, histograms and run CSV are named errors with
# exit 1, and no empty or partial file is left; /dev/full as the summary is an error too. A
# finite controller whose plant never comes, or dies, gives up after --plant-timeout (exit 4).
# All functional (exit codes, messages, files): no timing check.
source "$(dirname "$0")/lib.sh"
url=$(url_for "$1")
P=(--lcm-url "$url" --no-mlock --rt-priority 0 --cpu -1 --quiet)
scenario=$SRC/scenarios/planar2_line.yaml
PLANT=$BUILD/plant/augtask-plant
CTRL=$BUILD/controller/augtask-controller
full=$work/full
mount_small_tmpfs "$full" 64k
trap 'kill $(jobs -p) 2>/dev/null || true; umount "$full" 2>/dev/null || true; [ -n "${KEEP_WORK:-}" ] || rm -rf "$work"' EXIT
dd if=/dev/zero of="$full/filler" bs=1k count=200 2> /dev/null || true
# A lockstep pair of 0.3 s, every output on the full disk.
"$PLANT" --scenario "$scenario" "${P[@]}" --mode lockstep --duration 0.3 \
  --summary-json "$full/plant.json" --histograms "$full/plant_hist.csv" > "$work/plant.log" 2>&1 & plant=$!
rc=0
timeout -s KILL 60 "$CTRL" --scenario "$scenario" "${P[@]}" --duration 0.3 --summary-json "$full/controller.json" \
  --histograms "$full/controller_hist.csv" --csv "$full/run.csv" > "$work/controller.log" 2>&1 || rc=$?
prc=0; wait $plant || prc=$?
[ "$prc" -eq 1 ] || fail "plant on a full disk: exit $prc (expected 1): $(cat "$work/plant.log")"
[ "$rc" -eq 1 ] || fail "controller on a full disk: exit $rc (expected 1): $(cat "$work/controller.log")"
for f in plant.json plant_hist.csv; do
  grep -qF "augtask-plant: error: $full/$f: error while writing: No space left on device" "$work/plant.log" ||
    fail "the plant did not name $f: $(cat "$work/plant.log")"
done
for f in controller.json controller_hist.csv run.csv; do
  grep -qF "augtask-controller: error: $full/$f: " "$work/controller.log" ||
    fail "the controller did not name $f: $(cat "$work/controller.log")"
done
left=$(ls -A "$full" | grep -v '^filler$' || true)
[ -z "$left" ] || fail "files left on the full disk: $left"
echo "ok full disk: plant exit $prc, controller exit $rc; $(grep -m1 error "$work/plant.log")"
# /dev/full as the summary: the device is written in place (never renamed over) and fails.
rc=0; out=$("$PLANT" --scenario "$scenario" "${P[@]}" --mode realtime --duration 0.1 --summary-json /dev/full 2>&1) || rc=$?
[ "$rc" -eq 1 ] && grep -qF "/dev/full: error while writing: No space left on device" <<< "$out" ||
  fail "/dev/full summary: exit $rc: $out"
[ -c /dev/full ] || fail "/dev/full is no longer a device"
echo "ok /dev/full: exit $rc"
# No plant at all: a finite controller gives up after --plant-timeout.
rc=0; out=$(timeout -s KILL 30 "$CTRL" --scenario "$scenario" "${P[@]}" --duration 1 --plant-timeout 0.5 2>&1) || rc=$?
[ "$rc" -eq 4 ] || fail "controller without a plant: exit $rc (expected 4): $out"
grep -qF "augtask-controller: error: no plant for 0.5 s (--plant-timeout)" <<< "$out" || fail "no message: $out"
echo "ok no plant: exit $rc: $(tail -1 <<< "$out")"
# The plant ends (0.5 s realtime run) long before the controller's 60 s: it gives up.
"$PLANT" --scenario "$scenario" "${P[@]}" --mode realtime --duration 0.5 > "$work/plant2.log" 2>&1 & plant=$!
rc=0; out=$(timeout -s KILL 30 "$CTRL" --scenario "$scenario" "${P[@]}" --duration 60 --plant-timeout 1 2>&1) || rc=$?
wait $plant || fail "plant exited non-zero: $(cat "$work/plant2.log")"
[ "$rc" -eq 4 ] || fail "controller after its plant died: exit $rc (expected 4): $out"
grep -qF "no plant for 1.0 s (--plant-timeout)" <<< "$out" || fail "no message: $out"
echo "ok plant gone: exit $rc"
