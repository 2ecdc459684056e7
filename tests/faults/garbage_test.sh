#!/usr/bin/env bash
# Garbage on every channel the plant and controller subscribe to: each kind is dropped, counted
# and never applied; both processes keep running and the loop keeps its deadlines.
# Functional (plain asserts, first): the garbage starts once the controller has control; the
# log holds the plant's states; every kind rejected and counted on its side; no forged state
# re-initialised the controller; no plant state at a forged command's position; both processes
# exit 0. Timing (timing.py, judged against the stall probe run throughout): >= 95% of engaged
# ticks on time, and no watchdog trip beyond the machine's own stalls of the controller's CPU.
# AUGTASK_TEST_LATE_LOOP=1 makes the controller late on purpose (lib.sh).
source "$(dirname "$0")/lib.sh"
scenario=$SRC/scenarios/puma7_kinematic.yaml
url=$(url_for "$1")
start_logger "$url"
start_stall_probe
start_plant "$scenario" "$url" 9
start_controller "$scenario" "$url"
make_late_if_asked $controller
sleep 1
wait_for_plant_control granted
kinds=(random other-type wrong-joints nan inf out-of-limits future-seq stale-seq stranger)
for target in command state; do
  for k in "${kinds[@]}"; do
    "$INJECT" --lcm-url "$url" --target $target --kind $k --count 200 --rate 1000 --joints 7 \
      --sent-csv "$work/forged.csv" >> "$work/inject_$target.log" || fail "augtask-inject $target $k"
  done
done
finish_run "$scenario"
$PY - "$work" "$(dirname "$0")" <<'PY'
import csv, json, sys
w = sys.argv[1]
p = json.load(open(f"{w}/plant.json")); c = json.load(open(f"{w}/controller.json"))
sys.path.insert(0, sys.argv[2])
from states import plant_states, steps_per_tick, applied_forgeries
from stalls import stalls_on, describe
from timing import TimingChecks
timing = TimingChecks(f"{w}/stalls.hist")
stalls = timing.stalls
rows = plant_states(f"{w}/states.csv", session=p["session_id"])
assert len(rows) >= 8000, f"only {len(rows)} of the plant's states found in the log"
step = max(s for _, s in steps_per_tick(rows))
hits, forged = applied_forgeries(rows, f"{w}/forged.csv")
engaged = p["ticks_on_time"] + p["deadline_misses"]
print(f"plant rejected: decode {p['rejected_decode']} (random + other type: 400 sent), joint count "
      f"{p['rejected_joint_count']} (200), non-finite {p['rejected_non_finite']} (400), out of limits "
      f"{p['rejected_out_of_limits']} (200), future seq {p['rejected_future_seq']} (200), stale "
      f"{p['rejected_stale']} + late {p['late_commands']} (200), wrong session {p['rejected_wrong_session']} (200)")
print(f"controller rejected states: {c['states_rejected']} (1800 sent: wrong session {c['states_wrong_session']}, "
      f"bad seq {c['states_bad_seq']}, out of limits {c['states_out_of_limits']}); initialisations {c['initialisations']}")
print(f"plant states at a forged command's position: {hits} of {len(rows)} (forged commands: {forged}); "
      f"largest joint step per tick {step:.2e} rad (information); on time "
      f"{100 * p['ticks_on_time'] / max(engaged, 1):.2f}%, watchdog trips {p['watchdog_trips']}")
print(describe(stalls))
assert p["rejected_decode"] >= 400 and p["rejected_joint_count"] >= 200
assert p["rejected_non_finite"] >= 400 and p["rejected_future_seq"] >= 200
assert p["rejected_wrong_session"] >= 200
# A forged out-of-limits command whose sniffed seq aged meanwhile is rejected as stale first:
# every one of these 400 must be dropped, under one reason or the other.
assert p["rejected_out_of_limits"] + p["rejected_stale"] + p["late_commands"] >= 400
# Every forged state that reached the controller was dropped and counted; UDP may lose a few
# on the way (not the controller's doing), so allow 2%, beside what the kernel dropped from the
# controller's full socket buffer on a busy machine (read but never: never acted on either).
# Acting on one would re-initialise the controller or move the arm, both checked below.
drops = int(open(f"{w}/controller_udp_drops").read())
# What the injector says it sent (a send the kernel refused on a busy machine is not sent).
sent_states = sum(int(l.rsplit("sent ", 1)[1]) for l in open(f"{w}/inject_state.log") if "sent " in l)
print(f"controller socket: {drops} datagrams dropped by the kernel (receive buffer full)")
print(f"forged states sent: {sent_states} of 1800")
assert c["states_rejected"] + drops >= 0.98 * sent_states, \
    f"forged states neither rejected nor counted: {c['states_rejected']} + {drops} dropped of {sent_states}"
assert c["initialisations"] == 1, "a forged state re-initialised the controller"
assert forged >= 1400, "the injector did not record its forged commands"
assert hits == 0, f"{hits} plant states are at a forged command's position: it was applied"
# Timing. A trip is the loop's fault unless the machine itself stopped the controller's CPU
# (cpu1) as long.
timing.check(p["watchdog_trips"] <= stalls_on(stalls, 1),
             f"the loop stalled into the watchdog: {p['watchdog_trips']} trips, "
             f"{stalls_on(stalls, 1)} machine stalls on cpu1")
share = p["ticks_on_time"] / max(engaged, 1)
timing.check(share >= 0.95, f"deadlines not kept: {100 * share:.2f}% of {engaged} engaged ticks "
             f"on time ({p['deadline_misses']} misses), < 95%")
timing.finish()
PY
