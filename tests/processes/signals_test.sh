#!/usr/bin/env bash
# Signals: a closed stdout (| head -1) does not kill any process (SIGPIPE is ignored, writes fail
# with EPIPE), and SIGINT in the middle of a lockstep run makes plant and controller exit 130
# with their summaries printed and written.
# All checks are functional (exit codes, summaries); lockstep has no deadlines. The SIGINT comes
# once the pair is in the middle of its run, as its log says (a bounded wait), not after a fixed
# sleep that a slow machine could make fall into the plant's set-up.
# usage: signals_test.sh PORT
source "$(dirname "$0")/lib.sh"
url=$(url_for "$1")
scenario=$SRC/scenarios/planar2_line.yaml
rt=(--rt-priority 0 --cpu -1 --no-mlock)
# (exec: a background job's PID is then the process itself, which a signal must reach.)
plant() { exec "$BUILD/plant/augtask-plant" --scenario "$scenario" --lcm-url "$url" --mode lockstep "${rt[@]}" "$@"; }
controller() { exec "$BUILD/controller/augtask-controller" --scenario "$scenario" --lcm-url "$url" "${rt[@]}" "$@"; }

# SIGPIPE: both loop processes of a 1.5 s lockstep run write into a pipe that closed after the
# first line; each must finish its run and exit 0, not die of SIGPIPE (141).
set +o pipefail
controller --duration 1.5 | head -1 > /dev/null &
sleep 0.5
plant --duration 1.5 | head -1 > /dev/null; plant_rc=${PIPESTATUS[0]}
wait %1  # (a background pipeline's status is head's: the controller is checked below)
set -o pipefail
[ "$plant_rc" -eq 0 ] || fail "plant | head -1 exited $plant_rc (141: killed by SIGPIPE)"
"$BUILD/controller/augtask-offline" --scenario "$scenario" --csv "$work/ideal.csv" | head -c1 > /dev/null ||
  fail "augtask-offline | head -c1 exited ${PIPESTATUS[0]}"
echo "ok: SIGPIPE: plant | head -1 exit $plant_rc; augtask-offline | head -c1 exit 0"
# The controller, on its own, through a closed pipe (its status is not the pipeline's above).
mkfifo "$work/fifo"
controller --duration 1.5 > "$work/fifo" & c=$!
head -1 "$work/fifo" > /dev/null
(plant --duration 1.5 > /dev/null)
wait $c; rc=$?
[ "$rc" -eq 0 ] || fail "controller > closed pipe exited $rc (141: killed by SIGPIPE)"
echo "ok: SIGPIPE: controller into a closed pipe exit 0"

# SIGINT in lockstep: a 1-hour run (lockstep runs ~40x faster than real time) interrupted once a second of it has run (puma7_artificial: its
# reference is periodic, so it stays within reach for the whole hour).
scenario=$SRC/scenarios/puma7_artificial.yaml
controller --duration 3600 --summary-json "$work/controller.json" > "$work/controller.log" 2>&1 & c=$!
sleep 0.5
plant --duration 3600 --summary-json "$work/plant.json" > "$work/plant.log" 2>&1 & p=$!
wait_for_line "$work/controller.log" "t = 1 s" 60 "a second of the lockstep run" $p
kill -INT $p; rc=0; wait $p || rc=$?
[ "$rc" -eq 130 ] || fail "plant: SIGINT in lockstep exited $rc, not 130: $(tail -3 "$work/plant.log")"
grep -q "summary" "$work/plant.log" || fail "plant printed no summary: $(cat "$work/plant.log")"
! grep -q "lockstep timeout" "$work/plant.log" || fail "plant called SIGINT a lockstep timeout"
grep -q '"exit_code": 130' "$work/plant.json" || fail "plant summary JSON: $(cat "$work/plant.json")"
kill -INT $c; rc=0; wait $c || rc=$?
[ "$rc" -eq 130 ] || fail "controller: SIGINT in lockstep exited $rc, not 130: $(tail -3 "$work/controller.log")"
[ -s "$work/controller.json" ] || fail "controller wrote no summary JSON"
grep -q "summary\|stopped" "$work/controller.log" || fail "controller printed no summary"
echo "ok: SIGINT in lockstep: plant and controller exit 130 with their summaries"
