# Helpers for the fault tests (sourced): a realtime plant + controller pair with a logger, on
# this test's own LCM port.
source "$(dirname "${BASH_SOURCE[0]}")/../processes/lib.sh"
INJECT=$BUILD/tools/augtask-inject
# A small tmpfs mounted on DIR (a disk to fill); exits 77 (skip) where mounting is not allowed.
# The caller's trap unmounts it.
mount_small_tmpfs() {  # dir size
  mkdir -p "$1"
  if ! mount -t tmpfs -o "size=$2" tmpfs "$1" 2> /dev/null; then
    echo "SKIP: cannot mount a small tmpfs here (needs root outside a restricted container)"
    exit 77
  fi
}
# The run's logger, as scripts/run starts it (augtask-logger), up once it says so. With
# AUGTASK_TEST_LOGGER=lcm-logger, LCM's own lcm-logger instead (to measure it: docs/validation.md).
start_logger() {  # url
  if [ "${AUGTASK_TEST_LOGGER:-}" = lcm-logger ]; then
    lcm-logger -q -f --lcm-url="$1&recv_buf_size=16777216" --channel="augtask/.*" "$work/log.lcm" \
      > "$work/logger.log" 2>&1 &
    logger=$!
    sleep 0.5
    return
  fi
  "$BUILD/tools/augtask-logger" --lcm-url "$1" "$work/log.lcm" > "$work/logger.log" 2>&1 &
  logger=$!
  wait_for_line "$work/logger.log" "^augtask-logger: recording" 10 "augtask-logger start" $logger
}
stop_logger() {  # SIGINT; augtask-logger must then end 0 (everything written)
  local rc=0
  sleep 0.2; kill -INT $logger 2>/dev/null || true; wait $logger 2>/dev/null || rc=$?
  [ "${AUGTASK_TEST_LOGGER:-}" = lcm-logger ] || [ $rc = 0 ] ||
    fail "augtask-logger exited $rc: $(tail -3 "$work/logger.log")"
}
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
  udp_drops $controller > "$work/controller_udp_drops"  # (see udp_drops, below)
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
# Who controls the plant, from its log (start_plant does not pass --quiet): "granted" after
# "control granted to controller ...", "released" after the watchdog's "control of controller
# ... released (holding)", "none" before either. The loop's log reaches the file within its
# printer's period.
plant_control() {
  local last
  last=$(grep -oE "control granted|released \(holding\)" "$work/plant.log" 2>/dev/null | tail -1) || true
  case "$last" in
    "control granted") echo granted ;;
    released*) echo released ;;
    *) echo none ;;
  esac
}
# Waits until plant_control says $1, up to $2 s (10 by default), else fails naming the wait: a
# test acts once the pair is up (or the hold came), not after a sleep that assumes a fast machine.
wait_for_plant_control() {  # granted|released [timeout_s]
  local tries=$(( ${2:-10} * 20 ))
  until [ "$(plant_control)" = "$1" ]; do
    tries=$((tries - 1))
    [ $tries -gt 0 ] || fail "control of the plant not $1 within ${2:-10} s: $(tail -3 "$work/plant.log")"
    sleep 0.05
  done
}
# One baseline for a test made of several runs, each with its own probe: the histograms summed
# (per CPU), so that timing.py judges the whole test's noise; each run keeps its own for excuses.
merge_stall_probes() {  # out in...
  $PY - "$@" <<'PY'
import sys
out, ins = sys.argv[1], sys.argv[2:]
rows, fields = {}, {}
for path in ins:
    for line in open(path):
        if line.startswith("# ") and ":" in line:
            name, _, values = line[2:].partition(":")
            if values.split() and all(v.isdigit() for v in values.split()):
                fields.setdefault(name, []).append([int(v) for v in values.split()])
        elif line.strip() and not line.startswith("#"):
            us, *counts = line.split()
            acc = rows.setdefault(us, [0] * len(counts))
            rows[us] = [a + int(c) for a, c in zip(acc, counts)]
combine = {"Min Latencies": min, "Max Latencies": max}
with open(out, "w") as f:
    f.write("# Histogram\n")
    for us in sorted(rows, key=int):
        f.write(us + " " + "\t".join(f"{n:06d}" for n in rows[us]) + "\n")
    for name in ("Total", "Min Latencies", "Avg Latencies", "Max Latencies", "Histogram Overflows"):
        if name not in fields:
            continue
        per_cpu = zip(*fields[name])
        if name == "Avg Latencies":  # weighted by each run's wake-ups
            totals = list(zip(*fields["Total"]))
            values = [sum(a * t for a, t in zip(avgs, tot)) // max(sum(tot), 1)
                      for avgs, tot in zip(per_cpu, totals)]
        else:
            values = [combine.get(name, sum)(v) for v in per_cpu]
        width = 9 if name == "Total" else 5
        f.write(f"# {name}: " + " ".join(f"{v:0{width}d}" for v in values) + "\n")
PY
}
# Datagrams the kernel dropped for a process's UDP sockets because their receive buffer was full
# (/proc/net/udp's drops column, for the socket inodes the process holds): what a flood brought
# that the process never read. Read while the process still runs.
udp_drops() {  # pid
  local inodes
  inodes=$(find /proc/"$1"/fd -lname 'socket:*' -printf '%l\n' 2>/dev/null | tr -dc '0-9\n' | sort -u | tr '\n' ' ')
  awk -v list="$inodes" 'BEGIN { n = split(list, a, " "); for (i = 1; i <= n; i++) want[a[i]] = 1 }
    NR > 1 && ($10 in want) { s += $13 } END { print s + 0 }' /proc/net/udp
}
# Waits until a live renderer wrote N frames into DIR (OSMesa's buffers come with the first
# ones), up to S s, else fails.
wait_for_frames() {  # dir n s
  local i
  for i in $(seq $(( $3 * 20 ))); do
    [ "$(find "$1" -name 'frame_*.png' 2>/dev/null | wc -l)" -ge "$2" ] && return 0
    sleep 0.05
  done
  fail "the renderer wrote fewer than $2 frames in $3 s: $(tail -3 "$work/render.log" 2>/dev/null)"
}
# The hostile-datagram tests (hostile_datagrams, memory_bombs): `procs` holds "name pid" of every
# process under attack; memory() samples each (labelled $label) into memory.txt.
memory() {  # label: one line per process, "label name VmRSS_kB VmLck_kB", into memory.txt
  for entry in "${procs[@]}"; do
    set -- $entry
    awk -v l="$label" -v n="$1" '/^VmRSS/ {r=$2} /^VmLck/ {k=$2} END {print l, n, r, k}' \
      "/proc/$2/status" >> "$work/memory.txt" 2>/dev/null || true
  done
}
alive() {  # every process under attack still runs
  for entry in "${procs[@]}"; do
    set -- $entry
    kill -0 "$2" 2>/dev/null || fail "$1 (pid $2) died: $(tail -3 "$work/$1.log" 2>/dev/null)"
  done
}
attack() {  # mode [args]: augtask-attack ($ATTACK) on $url; sends, samples memory every 0.25 s meanwhile, checks every process
  "$ATTACK" --lcm-url "$url" --mode "$@" >> "$work/attack.log" 2>&1 & local a=$!
  label=$1
  while kill -0 $a 2>/dev/null; do memory; sleep 0.25; done
  wait $a || fail "augtask-attack --mode $1 failed: $(tail -2 "$work/attack.log")"
  sleep 0.3; memory; alive
}

