# Helpers for the fault tests (sourced): a realtime plant + controller pair with a logger, on
# this test's own LCM port.
source "$(dirname "${BASH_SOURCE[0]}")/../processes/lib.sh"
INJECT=$BUILD/tools/augtask-inject
start_logger() {  # url
  lcm-logger -q -f --lcm-url="$1&recv_buf_size=16777216" --channel="augtask/.*" "$work/log.lcm" &
  logger=$!
  sleep 0.5
}
stop_logger() { sleep 0.2; kill -INT $logger 2>/dev/null || true; wait $logger 2>/dev/null || true; }
start_plant() {  # scenario url duration [extra args]
  "$BUILD/plant/augtask-plant" --scenario "$1" --lcm-url "$2" --mode realtime --duration "$3" \
    --summary-json "$work/plant.json" "${@:4}" > "$work/plant.log" 2>&1 &
  plant=$!
}
start_controller() {  # scenario url [extra args]
  "$BUILD/controller/augtask-controller" --scenario "$1" --lcm-url "$2" --forever --quiet \
    --summary-json "$work/controller.json" "${@:3}" > "$work/controller.log" 2>&1 &
  controller=$!
}
finish_run() {  # scenario: the plant ends by itself; stop the rest, write the CSVs
  wait $plant || fail "plant exited non-zero"
  kill -INT $controller; wait $controller || fail "controller exited non-zero"
  [ -z "${stall_probe:-}" ] || stop_stall_probe
  stop_logger
  to_csv "$1"
}
to_csv() {  # scenario
  "$BUILD/tools/augtask-log2csv" --scenario "$1" --log "$work/log.lcm" --csv "$work/run.csv" \
    --states-csv "$work/states.csv" --commands-csv "$work/commands.csv" \
    --plant-status-csv "$work/plant_status.csv" > "$work/log2csv.log"
}
