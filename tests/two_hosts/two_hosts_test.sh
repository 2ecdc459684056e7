#!/usr/bin/env bash
# Plant and controller in two network namespaces over LCM multicast (ttl=1):
#  1. lockstep puma7_artificial reproduces the single-host CSV;
#  2. a realtime run reports its round-trip distribution;
#  3. with 1% loss and 0.5 ms delay on the link, the plant counts the misses and the watchdog
#     never trips falsely: never after silence (losses), and in the normal build never after
#     late answers either.
# Functional (plain asserts, first): the lockstep controller CSV equals the single-host one; in
# the clean realtime run the controller engaged across the link (> 2000 engaged ticks of 3000,
# on time or missed); on the lossy link the plant counted misses. Timing, judged against the
# machine's own baseline over both realtime runs (lib.sh's stall probe, timing.py) and skipped
# (77) with it on a machine too noisy to hold it: > 2000 states answered in time across the
# clean link; on the lossy link no watchdog trip after silence and none after late answers
# beyond the machine's own stalls > 40 ms (the probe's), the latter not checked under ASan.
# Without network namespaces (not root, no CAP_NET_ADMIN) the test is skipped (77), saying why.
source "$(dirname "$0")/../processes/lib.sh"
if [ "$(id -u)" -ne 0 ] || ! ip netns add augtask-probe$$ 2>/dev/null; then
  echo "SKIP: cannot create network namespaces here (needs root and CAP_NET_ADMIN)"
  exit 77
fi
ip netns del augtask-probe$$
scenario=$SRC/scenarios/puma7_artificial.yaml
"$SRC/scripts/two-hosts" "$scenario" --mode lockstep --out "$work/lockstep"
"$BUILD/controller/augtask-offline" --scenario "$scenario" --csv "$work/ideal.csv" --quiet
# The controller's own record (the log may lose messages under load; run.csv is checked below).
cmp "$work/lockstep/controller.csv" "$work/ideal.csv" || fail "two-host lockstep differs from one host"
rows=$(( $(wc -l < "$work/lockstep/run.csv") - 1 ))
echo "lockstep across two hosts: identical to the single-host run (6000 ticks; the log holds $rows)"
start_stall_probe
"$SRC/scripts/two-hosts" "$scenario" --mode realtime --servo pd --duration 3 --out "$work/rt" | tail -1
"$SRC/scripts/two-hosts" "$scenario" --mode realtime --servo pd --duration 3 --delay-ms 0.5 --loss-pct 1 \
  --out "$work/lossy" | tail -1
stop_stall_probe
$PY - "$work" <<'PY'
import json, os, sys
from timing import TimingChecks
w = sys.argv[1]
rt = json.load(open(f"{w}/rt/plant_summary.json")); lossy = json.load(open(f"{w}/lossy/plant_summary.json"))
for name, p in (("clean link", rt), ("1% loss, 0.5 ms delay", lossy)):
    engaged = p["ticks_on_time"] + p["deadline_misses"]
    print(f"{name}: engaged {engaged} of {p['ticks']} ticks, on time {100*p['ticks_on_time']/max(engaged,1):.2f}%, "
          f"misses {p['deadline_misses']}, answered in time {p['rtt_samples']}, rtt p50 {p['rtt_p50_us']} us "
          f"p99 {p['rtt_p99_us']} us max {p['rtt_max_us']} us, watchdog trips {p['watchdog_trips']}")
late, silent = lossy["watchdog_trips_late"], lossy["watchdog_trips"] - lossy["watchdog_trips_late"]
print(f"1% loss, 0.5 ms delay: watchdog trips after silence {silent}, after late answers only {late}")
# Functional: the controller took part across the link (a tick is engaged once a command came,
# answered in time or not), and losses show as misses.
engaged = rt["ticks_on_time"] + rt["deadline_misses"]
assert engaged > 2000, f"the controller did not engage across the link: {engaged} engaged ticks of {rt['ticks']}"
assert lossy["deadline_misses"] > 0, "1% loss should show as misses"
timing = TimingChecks(f"{w}/stalls.hist")
excused = sum(timing.stalls["episodes"])  # the machine stopped a CPU (controller, plant or relay) > 40 ms
timing.check(rt["rtt_samples"] > 2000,
             f"only {rt['rtt_samples']} states answered in time across the clean link (<= 2000)")
# 50 losses in a row at 1% do not happen: a trip after silence is the link's or the loop's fault
# (no answer for 50 states) unless the machine itself stopped a CPU as long. In every build.
timing.check(silent <= excused,
             f"the watchdog tripped {silent} time(s) after silence on a link that only loses 1% "
             f"({excused} machine stalls)")
# A trip while late answers keep arriving means the answers missed their deadlines for 50
# states: the loop could not keep up with 0.5 ms more round trip. Checked in the normal build;
# under ASan + UBSan the controller, relay and plant run slower (one CI run, when the relay
# still added its own hop: round trip p50 917 us and one such trip), so there it is reported,
# not checked.
if os.environ.get("AUGTASK_SANITIZE", "OFF") in ("ON", "1", "TRUE"):
    print(f"sanitizer build: {late} trips after late answers (timing not representative; not checked)")
else:
    timing.check(late <= excused - silent,
                 f"the loop could not keep up with 0.5 ms of delay: {late} watchdog trip(s) after "
                 f"late answers ({excused} machine stalls, {silent} trips after silence)")
timing.finish()
PY
