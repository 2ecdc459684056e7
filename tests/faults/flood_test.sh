#!/usr/bin/env bash
# Flood: a stranger publishes valid-looking commands (another session id) at 20x the loop rate
# for 2 s. The plant applies only its controller's commands (at most one per tick) and keeps its
# deadlines as well as in the same run without the flood.
# Functional (plain asserts, first): the flood starts once the controller has control; the
# stranger's commands reach the plant (>= 90% read and rejected, or dropped by the kernel from
# its full socket buffer); none is applied; both processes exit 0.
# Timing (timing.py, judged against the stall probe run throughout): the plant reads >= 90% of
# the flood; the flood window's missed share at most twice the quiet window's + 1%, and no
# watchdog trip beyond the machine's own stalls of the controller's CPU. Under ASan only the
# watchdog bound is checked (see below).
source "$(dirname "$0")/lib.sh"
scenario=$SRC/scenarios/puma7_kinematic.yaml
url=$(url_for "$1")
start_logger "$url"
start_stall_probe
# The plant runs until 2.3 s after the flood (stopped below), as a 7.5 s run did with the flood
# at 3.2..5.2 s, so that a slow injector's flood still falls inside the plant's run.
start_plant "$scenario" "$url" 7.5 --forever
start_controller "$scenario" "$url"
sleep 3.2
wait_for_plant_control granted
flood_t0=$(date +%s.%N)
"$INJECT" --lcm-url "$url" --target command --kind stranger --count 40000 --rate 20000 --joints 7 \
  --sent-csv "$work/forged.csv" > "$work/inject.log"
flood_t1=$(date +%s.%N)
sleep 2.3
plant_drops=$(udp_drops $plant)
kill -INT $plant
finish_run "$scenario"
sanitized=$(sanitized_build)
$PY - "$work" "$(dirname "$0")" "$sanitized" "$flood_t0" "$flood_t1" "$plant_drops" <<'PY'
import csv, json, sys
w = sys.argv[1]
sanitized = sys.argv[3] == "1"
flood_t0, flood_t1 = float(sys.argv[4]), float(sys.argv[5])
p = json.load(open(f"{w}/plant.json"))
sys.path.insert(0, sys.argv[2])
from states import plant_statuses, bracket
st = plant_statuses(f"{w}/plant_status.csv")
def window(a, b):  # statuses a..b (1 Hz, cumulative): on-time share and rejects in between
    on = st[b]["ticks_on_time"] - st[a]["ticks_on_time"]; miss = st[b]["deadline_misses"] - st[a]["deadline_misses"]
    return on / max(on + miss, 1), miss, st[b]["rejected_commands"] - st[a]["rejected_commands"]
# The flood's window: from the last status before it to the first after it, by the statuses'
# own times (by row number it slid: row i is the plant's second i + 1, and the logger may lose
# some). The quiet one: from the first status (second 1) to the flood's. Both must exist.
a, b = bracket(st, flood_t0, flood_t1)
assert a is not None and a >= 1 and b is not None, \
    f"statuses {len(st)}: the flood is not inside the plant's run after a quiet second ({a}..{b})"
quiet_share, quiet_miss, _ = window(0, a)   # from second 1 to the flood: no flood
flood_share, flood_miss, rejected = window(a, b)  # the 2 s flood inside
print(f"flood: {rejected} stranger commands rejected in the flood window (40000 sent); "
      f"on time without flood {100*quiet_share:.2f}% ({quiet_miss} misses), with flood "
      f"{100*flood_share:.2f}% ({flood_miss} misses); watchdog trips {p['watchdog_trips']}")
print(f"whole run: {p['deadline_misses']} misses in {p['miss_episodes']} episodes (longest "
      f"{p['longest_miss_run']} ticks), {p['deadline_misses_in_stall']} of them where the plant "
      f"itself woke more than half a period late")
# The flood reached the plant: every stranger command arrived and was either read and rejected
# by the plant or dropped by the kernel from its full socket buffer (never read, so never
# applied). How many the plant read in time is throughput: a timing check below.
drops = int(sys.argv[6])
print(f"flood: the plant read and rejected {p['rejected_wrong_session']} stranger commands, the "
      f"kernel dropped {drops} datagrams from its full receive buffer (40000 sent)")
assert p["rejected_wrong_session"] + drops >= 0.9 * 40000, \
    f"stranger commands neither rejected nor dropped: {p['rejected_wrong_session']} + {drops} of 40000"
from stalls import stalls_on, describe
from timing import TimingChecks
timing = TimingChecks(f"{w}/stalls.hist")
stalls = timing.stalls
print(describe(stalls))
sys.path.insert(0, sys.argv[2])
from states import plant_states, applied_forgeries
hits, forged = applied_forgeries(plant_states(f"{w}/states.csv", session=p["session_id"]), f"{w}/forged.csv")
print(f"plant states at a stranger's command position: {hits} (stranger commands: {forged})")
assert hits == 0, "a stranger's command was applied"
# Timing. A trip is the flood's fault unless the machine itself stopped the controller's CPU as
# long.
timing.check(p["rejected_wrong_session"] >= 0.9 * 40000,
             f"the plant read only {p['rejected_wrong_session']} of 40000 stranger commands in "
             f"time ({drops} dropped by the kernel)")
timing.check(p["watchdog_trips"] <= stalls_on(stalls, 1),
             f"the flood stalled the loop into the watchdog: {p['watchdog_trips']} trips, "
             f"{stalls_on(stalls, 1)} machine stalls on cpu1")
# The deadline bound is checked in the build users run. Under ASan + UBSan every process here
# (plant, controller, injector) is instrumented, and the timing measures those binaries on the
# day's VM: CI's sanitizer pass (2026-12-15) missed 38 of 3,000 ticks in the flood window
# against 0 before it, with no machine stall over 9 ms, while its normal pass met the bound on
# the same VM. Here, 10 sanitizer runs missed 0-16 (0-13 before the flood), and the plant used
# 0.55 of a CPU during the flood against 0.49 in the normal build. As in
# fault_hostile_datagrams, that build checks what it is for: nothing applied from a stranger,
# no watchdog trip, no memory error.
if sanitized:
    print("ASan build: the deadline bound is not checked (see the comment above)")
else:
    timing.check((1 - flood_share) <= 2 * (1 - quiet_share) + 0.01,
                 f"the flood cost deadlines: {100 * (1 - flood_share):.2f}% missed in the flood "
                 f"window ({flood_miss}) > 2 x {100 * (1 - quiet_share):.2f}% without it "
                 f"({quiet_miss}) + 1%")
timing.finish()
PY
