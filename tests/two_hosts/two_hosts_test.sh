#!/usr/bin/env bash
# Plant and controller in two network namespaces over LCM multicast (ttl=1):
#  1. lockstep puma7_artificial reproduces the single-host CSV;
#  2. a realtime run reports its round-trip distribution;
#  3. with 1% loss and 0.5 ms delay on the link, the plant counts the misses and the watchdog
#     never trips falsely: never after silence (losses), and in the normal build never after
#     late answers either.
source "$(dirname "$0")/../processes/lib.sh"
if [ "$(id -u)" -ne 0 ] || ! ip netns add augtask-probe$$ 2>/dev/null; then
  echo "SKIP: cannot create network namespaces here (needs root and CAP_NET_ADMIN)"
  exit 0
fi
ip netns del augtask-probe$$
scenario=$SRC/scenarios/puma7_artificial.yaml
"$SRC/scripts/two-hosts" "$scenario" --mode lockstep --out "$work/lockstep"
"$BUILD/controller/augtask-offline" --scenario "$scenario" --csv "$work/ideal.csv" --quiet
# The controller's own record (the log may lose messages under load; run.csv is checked below).
cmp "$work/lockstep/controller.csv" "$work/ideal.csv" || fail "two-host lockstep differs from one host"
rows=$(( $(wc -l < "$work/lockstep/run.csv") - 1 ))
echo "lockstep across two hosts: identical to the single-host run (6000 ticks; the log holds $rows)"
"$SRC/scripts/two-hosts" "$scenario" --mode realtime --servo pd --duration 3 --out "$work/rt" | tail -1
start_stall_probe
"$SRC/scripts/two-hosts" "$scenario" --mode realtime --servo pd --duration 3 --delay-ms 0.5 --loss-pct 1 \
  --out "$work/lossy" | tail -1
stop_stall_probe
$PY - "$work" "$(dirname "$0")/../processes" <<'PY'
import json, sys
w = sys.argv[1]
sys.path.insert(0, sys.argv[2])
from stalls import machine_stalls, describe
stalls = machine_stalls(f"{w}/stalls.hist")
rt = json.load(open(f"{w}/rt/plant_summary.json")); lossy = json.load(open(f"{w}/lossy/plant_summary.json"))
for name, p in (("clean link", rt), ("1% loss, 0.5 ms delay", lossy)):
    engaged = p["ticks_on_time"] + p["deadline_misses"]
    print(f"{name}: on time {100*p['ticks_on_time']/max(engaged,1):.2f}%, misses {p['deadline_misses']}, "
          f"rtt p50 {p['rtt_p50_us']} us p99 {p['rtt_p99_us']} us max {p['rtt_max_us']} us, watchdog trips {p['watchdog_trips']}")
assert rt["rtt_samples"] > 2000, "the controller did not answer across the link"
assert lossy["deadline_misses"] > 0, "1% loss should show as misses"
print(describe(stalls))
excused = sum(stalls["episodes"])  # the machine stopped a CPU (controller, plant or relay) > 40 ms
late, silent = lossy["watchdog_trips_late"], lossy["watchdog_trips"] - lossy["watchdog_trips_late"]
print(f"1% loss, 0.5 ms delay: watchdog trips after silence {silent}, after late answers only {late}")
# 50 losses in a row at 1% do not happen: a trip after silence is the link's or the loop's fault
# unless the machine itself stopped a CPU as long. In every build.
assert silent <= excused, "the watchdog tripped on a link that only loses 1%"
# A trip while late answers keep arriving means the answers missed their deadlines for 50
# states: the loop could not keep up with 0.5 ms more round trip. That is a timing claim, checked in the normal build;
# under ASan + UBSan the controller, relay and plant run slower (one CI run, when the relay
# still added its own hop: round trip p50 917 us and one such trip), so there it is reported,
# not asserted.
import os
if os.environ.get("AUGTASK_SANITIZE", "OFF") in ("ON", "1", "TRUE"):
    print(f"sanitizer build: {late} trips after late answers (timing not representative; not checked)")
else:
    assert late <= excused - silent, "the loop could not keep up with 0.5 ms of delay"
PY
