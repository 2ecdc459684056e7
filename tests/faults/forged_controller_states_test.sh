#!/usr/bin/env bash
# Authority that a few datagrams cannot take away (issue 24, item 2), no key. A stranger copies
# the plant's newest state and sends it back with seq + 10, + 11, + 12 (augtask-attack --mode
# other-controller-states): first naming another controller (before: 3 such states made the
# controller print "controlled by another controller" and exit 3, the plant then held), 60 in
# bursts of 3 at 20/s; then keeping the controller id (the seq jump alone: before, 40 states
# made 357 seq gaps, seq + 10 being taken at once). Now the jumps are held until the plant's
# own next states confirm them, which they never do, and the plant keeps granting us.
# Functional only (plain asserts): the controller still runs after both attacks and stops on
# SIGINT with exit 0; no forged jump adopted; the plant granted control once and refused nothing
# from another controller; the controller never gave up (other_controller_id 0).
source "$(dirname "$0")/lib.sh"
ATTACK=$BUILD/tools/augtask-attack
scenario=$SRC/scenarios/puma7_kinematic.yaml
url=$(url_for "$1")
start_logger "$url"
start_plant "$scenario" "$url" 6
start_controller "$scenario" "$url"
wait_for_plant_control granted
"$ATTACK" --lcm-url "$url" --mode other-controller-states --count 60 --rate 20 > "$work/attack.log" 2>&1 ||
  fail "augtask-attack failed: $(cat "$work/attack.log")"
kill -0 $controller 2>/dev/null || fail "the controller stopped: $(tail -2 "$work/controller.log")"
"$ATTACK" --lcm-url "$url" --mode other-controller-states --count 40 --rate 20 \
  --keep-controller-id >> "$work/attack.log" 2>&1 || fail "augtask-attack failed: $(cat "$work/attack.log")"
kill -0 $controller 2>/dev/null || fail "the controller stopped: $(tail -2 "$work/controller.log")"
finish_run "$scenario"
cat "$work/attack.log"
$PY - "$work" <<'PY'
import json, sys
w = sys.argv[1]
p = json.load(open(f"{w}/plant.json")); c = json.load(open(f"{w}/controller.json"))
print(f"controller: other controller named by {c['states_other_controller']} accepted states, "
      f"held {c['states_seq_held']} (confirmed the plant's {c['states_held_confirmed']}), far jumps "
      f"adopted {c['seq_jumps_adopted']}, seq gaps {c['seq_gaps']}, ticks {c['ticks']}; plant: grants "
      f"{p['control_grants']}, refused from another controller {p['rejected_other_controller']}, "
      f"ticks holding {p['ticks_holding']} of {p['ticks']}, watchdog trips {p['watchdog_trips']}")
assert c["other_controller_id"] == 0, "the controller gave up"
assert c["states_other_controller"] == 0, "a forged state naming another controller was accepted"
assert c["seq_jumps_adopted"] == 0, "a forged jump was adopted"
# Forged states held and never confirmed: at least most of the 100 sent (UDP may lose some).
assert c["states_seq_held"] - c["states_held_confirmed"] >= 90, "forged states not held"
assert p["control_grants"] == 1 and p["rejected_other_controller"] == 0
assert c["initialisations"] == 1 and c["plant_losses"] == 0, "the controller lost its plant run"
PY
