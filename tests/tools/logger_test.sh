#!/usr/bin/env bash
# augtask-logger (tools/logger.h) records what scripts/run's lcm-logger recorded, in the same
# format (functional only, no timing):
#  1. a run's log (written by LCM's own writer) played over LCM into augtask-logger, with hostile
#     datagrams in between (a fragmented message, another channel, junk bytes): the new log holds
#     exactly the run's events, byte for byte (channel and data, in order; event numbers 0..N-1),
#     read by LCM's Python EventLog, the project's reader (augtask-log2csv: the same CSVs as
#     from the original), and the hostile datagrams are counted as refused, not recorded;
#  2. a full disk (/dev/full): exit 1 naming the file and the error, on its own;
#  3. bad set-up: a missing folder, a bad URL, 9 channels, a non-printable channel: exit 1 with a
#     message naming it; --help: exit 0.
# usage: logger_test.sh PORT
source "$(dirname "$0")/../processes/lib.sh"
LOGGER=$BUILD/tools/augtask-logger
url=$(url_for "$1")
scenario=$SRC/scenarios/planar2_line.yaml
export PYTHONPATH="$BUILD/lcm:$PYTHONPATH"  # LCM 1.5.3's Python module (scripts/setup)
"$BUILD/tests/render/augtask-render-test-log" --scenario "$scenario" --out "$work/ref.lcm" \
  --duration 0.3 > /dev/null

# Plays `ref` (every event on its channel, in order) over LCM with hostile datagrams every 50
# events; prints the bytes the good events take in a log.
play() {  # ref
  $PY - "$1" "$url" <<'PY'
import lcm, socket, sys
ref, url = sys.argv[1], sys.argv[2]
lc = lcm.LCM(url)
raw = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
raw.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, 0)
port = int(url.split(":")[2].split("?")[0])
size = 0
for i, e in enumerate(lcm.EventLog(ref, "r")):
    if i % 50 == 0:
        lc.publish("augtask/state", bytes(100000))      # fragmented (LC03): refused
        lc.publish("augtask/junk", b"x" * 40)           # a channel not recorded
        raw.sendto(b"garbage!" * 3, ("239.255.76.67", port))  # no LCM magic
    lc.publish(e.channel, e.data)
    size += 28 + len(e.channel) + len(e.data)
print(size)
PY
}

# 1. Byte for byte, through LCM's reader and ours.
"$LOGGER" --lcm-url "$url" "$work/new.lcm" > "$work/logger.log" 2>&1 &
logger=$!
wait_for_line "$work/logger.log" "^augtask-logger: recording 5 channels" 10 "logger start" $logger
expected=$(play "$work/ref.lcm")
# Flushed every 0.1 s: wait (20 s at most, on any machine) until every byte is in the file. What
# is played (about 4 MB of datagrams with the fragments) fits in the logger's receive buffer
# (16 MB asked), so a slow or busy machine delays the log but loses nothing.
for i in $(seq 200); do
  [ "$(stat -c %s "$work/new.lcm")" -ge "$expected" ] && break
  sleep 0.1
done
kill -INT $logger
rc=0; wait $logger || rc=$?
cat "$work/logger.log"
[ $rc = 0 ] || fail "augtask-logger exited $rc on SIGINT"
[ "$(stat -c %s "$work/new.lcm")" = "$expected" ] ||
  fail "the log has $(stat -c %s "$work/new.lcm") bytes, the run's events $expected"
grep -q "new.lcm: $(( $($PY -c 'import lcm,sys; print(sum(1 for _ in lcm.EventLog(sys.argv[1], "r")))' "$work/ref.lcm") )) events written ($expected bytes)" \
  "$work/logger.log" || fail "the summary does not count the events and bytes written"
grep -qE "refused [0-9]+ datagrams \([1-9][0-9]* fragments, [1-9][0-9]* on other channels, [1-9][0-9]* malformed" \
  "$work/logger.log" || fail "the hostile datagrams are not counted as refused"
$PY - "$work/ref.lcm" "$work/new.lcm" <<'PY'
import lcm, sys
ref = [(e.channel, bytes(e.data)) for e in lcm.EventLog(sys.argv[1], "r")]
new = list(lcm.EventLog(sys.argv[2], "r"))
assert [e.eventnum for e in new] == list(range(len(new))), "event numbers are not 0..N-1"
got = [(e.channel, bytes(e.data)) for e in new]
assert got == ref, f"{len(got)} events recorded, {len(ref)} played; first difference at " + \
    str(next((i for i, (a, b) in enumerate(zip(got, ref)) if a != b), min(len(got), len(ref))))
print(f"LCM's EventLog: {len(new)} events, byte for byte those played")
PY
for log in ref new; do
  "$BUILD/tools/augtask-log2csv" --scenario "$scenario" --log "$work/$log.lcm" \
    --csv "$work/$log.csv" --states-csv "$work/${log}_states.csv" > "$work/log2csv_$log.txt" ||
    fail "augtask-log2csv refused the $log log: $(cat "$work/log2csv_$log.txt")"
done
[ "$(wc -l < "$work/ref.csv")" -gt 100 ] || fail "the reference run CSV has too few rows"
cmp "$work/ref.csv" "$work/new.csv" || fail "augtask-log2csv: the run CSV differs from the original's"
cmp "$work/ref_states.csv" "$work/new_states.csv" || fail "augtask-log2csv: the states CSV differs"
echo "augtask-log2csv: the same CSVs as from the original log"

# 2. A full disk: the first flush fails; the logger stops by itself, exit 1, naming the error.
"$LOGGER" --lcm-url "$url" /dev/full > "$work/full.log" 2>&1 &
logger=$!
wait_for_line "$work/full.log" "^augtask-logger: recording" 10 "logger start on /dev/full" $logger
play "$work/ref.lcm" > /dev/null
rc=0
for i in $(seq 100); do kill -0 $logger 2>/dev/null || break; sleep 0.1; done
kill -0 $logger 2>/dev/null && fail "augtask-logger still runs 10 s after its writes failed"
wait $logger || rc=$?
cat "$work/full.log"
[ $rc = 1 ] || fail "augtask-logger on a full disk exited $rc, not 1"
grep -q "error: /dev/full: error while writing the LCM log at byte 0: No space left on device" \
  "$work/full.log" || fail "no clear error for the full disk"

# 3. Set-up errors: exit 1, the message names what is wrong.
expect_error() {  # pattern args...
  local rc=0
  "$LOGGER" "${@:2}" > "$work/err.log" 2>&1 || rc=$?
  [ $rc = 1 ] || fail "augtask-logger ${*:2}: exit $rc, not 1"
  grep -q -- "$1" "$work/err.log" || fail "augtask-logger ${*:2}: no '$1' in: $(cat "$work/err.log")"
}
expect_error "$work/none/x.lcm: cannot write the LCM log: No such file or directory" \
  --lcm-url "$url" "$work/none/x.lcm"
expect_error "LCM URL 'udpm://10.0.0.1:1': '10.0.0.1' is not an IPv4 multicast group" \
  --lcm-url "udpm://10.0.0.1:1" "$work/x.lcm"
expect_error "9 channels: at most 8" --lcm-url "$url" --channel-prefix p/ --channel a \
  --channel b --channel c --channel d "$work/x.lcm"
expect_error "channel 'a	b': not printable ASCII" --lcm-url "$url" --channel "a	b" "$work/x.lcm"
"$LOGGER" --help | grep -q "lcm-logger's format" || fail "--help says nothing"
echo "logger: ok"
