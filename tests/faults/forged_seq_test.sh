#!/usr/bin/env bash
# Seq following (issue 12, item 7): seven forged states carrying the session id copied from the
# traffic and seq + 1000, + 2000, ... (2 ms apart). Before the controller followed the plant's
# sequence, they made it reject the next ~500 real states as "bad seq" and the plant's watchdog
# held the arm ~0.47 s. Now: only the forged states are dropped (no real one), the controller
# keeps its plant run, and the watchdog does not trip.
# Functional (plain asserts, first): the forged states come once the controller has control;
# at most the 7 forged states dropped for their seq, all as older than the followed seq; no
# jump adopted; one initialisation, no plant loss; both processes exit 0. Timing (timing.py,
# judged against the stall probe run throughout): no watchdog trip beyond the machine's own
# stalls of the controller's CPU (with the forged states harmless, only lateness can trip it).
source "$(dirname "$0")/lib.sh"
scenario=$SRC/scenarios/puma7_kinematic.yaml
url=$(url_for "$1")
start_logger "$url"
start_stall_probe
start_plant "$scenario" "$url" 4
start_controller "$scenario" "$url"
sleep 1.5
wait_for_plant_control granted
"$INJECT" --lcm-url "$url" --target state --kind seq-ahead --seq-step 1000 --count 7 --rate 500 \
  --joints 7 > /dev/null
finish_run "$scenario"
$PY - "$work" "$(dirname "$0")" <<'PY'
import json, sys
w = sys.argv[1]
from stalls import stalls_on, describe
from timing import TimingChecks
timing = TimingChecks(f"{w}/stalls.hist")
stalls = timing.stalls
p = json.load(open(f"{w}/plant.json")); c = json.load(open(f"{w}/controller.json"))
print(f"controller: bad seq {c['states_bad_seq']} (held jumps {c['states_seq_held']}, 7 forged sent), "
      f"jumps adopted {c['seq_jumps_adopted']}, initialisations {c['initialisations']}, plant losses "
      f"{c['plant_losses']}; plant: watchdog trips {p['watchdog_trips']}, ticks holding {p['ticks_holding']}")
print(describe(stalls))
# Every state dropped for its seq was a forged one (7 sent; UDP may lose one): no real state
# (a real state lost on the link holds the next few until they confirm the loss, ~3 ms:
# states_held_confirmed, acted on from then on; issue 24).
assert c["states_bad_seq"] - c["states_held_confirmed"] <= 7, \
    f"{c['states_bad_seq']} states dropped as bad seq: real ones among them"
assert c["states_bad_seq"] == c["states_seq_held"], "states dropped as older than the followed seq"
assert c["seq_jumps_adopted"] == 0, "a forged jump was adopted"
assert c["initialisations"] == 1 and c["plant_losses"] == 0, "the controller lost its plant run"
timing.check(p["watchdog_trips"] <= stalls_on(stalls, 1),
             f"the plant's watchdog tripped: {p['watchdog_trips']} trips, "
             f"{stalls_on(stalls, 1)} machine stalls on cpu1 ({p['ticks_holding']} ticks holding)")
timing.finish()
PY
