#!/usr/bin/env bash
# States and commands that cannot be forged (issue 12, item 7): plant and controller share a
# key (--auth-key). Forged commands and states with a wrong tag are dropped and counted on
# both sides and never move the arm; a valid command and a valid state recorded from the
# traffic and replayed 0.5 s later are refused by the seq rules; messages of the usual forged
# kinds without a tag are dropped as bad tags. Bad key files are set-up errors (exit 1, named).
# Functional (plain asserts, first): the bad key files refused; the forgeries start once the
# controller has control; both processes run with the key; forged and untagged messages dropped
# as bad tags on both sides (>= 98%), replays refused by the seq rules, none applied, one
# initialisation; both processes exit 0. Timing (timing.py, judged against the stall probe run
# throughout): >= 95% of engaged ticks on time, and no watchdog trip beyond the machine's own
# stalls of the controller's CPU.
source "$(dirname "$0")/lib.sh"
scenario=$SRC/scenarios/puma7_kinematic.yaml
url=$(url_for "$1")
key=$work/augtask.key
head -c 32 /dev/urandom > "$key"
chmod 600 "$key"

# Set-up errors first: a world-readable key, a short key, a missing key.
head -c 32 /dev/urandom > "$work/open.key"; chmod 644 "$work/open.key"
head -c 16 /dev/urandom > "$work/short.key"; chmod 600 "$work/short.key"
for bad in open:permissions short:"16 bytes" missing:"cannot open"; do
  name=${bad%%:*}; want=${bad#*:}
  for bin in plant/augtask-plant controller/augtask-controller; do
    rc=0
    "$BUILD/$bin" --scenario "$scenario" --lcm-url "$url" --duration 1 --auth-key "$work/$name.key" \
      > "$work/bad_$name.log" 2>&1 || rc=$?
    [ $rc -eq 1 ] || fail "$bin with the $name key file: exit $rc, expected 1"
    grep -q "$work/$name.key: auth key: .*$want" "$work/bad_$name.log" ||
      fail "$bin with the $name key file: $(cat "$work/bad_$name.log")"
  done
done

start_logger "$url"
start_stall_probe
start_plant "$scenario" "$url" 6 --auth-key "$key"
start_controller "$scenario" "$url" --auth-key "$key"
sleep 1
wait_for_plant_control granted
# Replays first (they record the first real message, then wait 0.5 s), in parallel with the
# forgeries.
"$INJECT" --lcm-url "$url" --target command --kind replay --replay-delay 0.5 --count 50 \
  --rate 500 --joints 7 > "$work/replay_command.log" &
replay_c=$!
"$INJECT" --lcm-url "$url" --target state --kind replay --replay-delay 0.5 --count 50 \
  --rate 500 --joints 7 > "$work/replay_state.log" &
replay_s=$!
wait $replay_c $replay_s
for target in command state; do
  "$INJECT" --lcm-url "$url" --target $target --kind bad-tag --count 200 --rate 1000 --joints 7 \
    --sent-csv "$work/forged.csv" > /dev/null
  for k in nan out-of-limits; do
    "$INJECT" --lcm-url "$url" --target $target --kind $k --count 100 --rate 1000 --joints 7 \
      --sent-csv "$work/forged.csv" > /dev/null
  done
done
finish_run "$scenario"
$PY - "$work" "$(dirname "$0")" <<'PY'
import json, sys
w = sys.argv[1]
sys.path.insert(0, sys.argv[2])
from states import plant_states, applied_forgeries
from stalls import stalls_on, describe
from timing import TimingChecks
timing = TimingChecks(f"{w}/stalls.hist")
stalls = timing.stalls
p = json.load(open(f"{w}/plant.json")); c = json.load(open(f"{w}/controller.json"))
rows = plant_states(f"{w}/states.csv", session=p["session_id"])
hits, forged = applied_forgeries(rows, f"{w}/forged.csv")
engaged = p["ticks_on_time"] + p["deadline_misses"]
print(f"plant: auth {p['auth']}, bad tag {p['rejected_bad_tag']} (400 forged commands sent), "
      f"stale {p['rejected_stale']} + late {p['late_commands']} (50 replayed), other reasons: "
      f"non-finite {p['rejected_non_finite']}, out of limits {p['rejected_out_of_limits']}, "
      f"watchdog trips {p['watchdog_trips']}, on time {100 * p['ticks_on_time'] / max(engaged, 1):.2f}%")
print(f"controller: auth {c['auth']}, bad tag {c['states_bad_tag']} (400 forged states sent), "
      f"bad seq {c['states_bad_seq']} (50 replayed), initialisations {c['initialisations']}")
print(f"plant states at a forged command's position: {hits} (forged commands recorded: {forged})")
print(describe(stalls))
assert p["auth"] and c["auth"], "a process ran without the key"
# Every forged command carries a wrong or no tag: all dropped as bad tags (UDP may lose 2%).
assert p["rejected_bad_tag"] >= 0.98 * 400, "forged commands not dropped as bad tags"
assert p["rejected_non_finite"] == 0 and p["rejected_out_of_limits"] == 0, \
    "an untagged command reached the other checks"
assert c["states_bad_tag"] >= 0.98 * 400, "forged states not dropped as bad tags"
# A replayed command (valid tag, old seq) is refused as stale or late, never applied.
assert p["rejected_stale"] + p["late_commands"] >= 0.98 * 50, "replayed commands not refused"
# A replayed state (valid tag, old seq) is older than the followed seq.
assert c["states_bad_seq"] >= 0.98 * 50, "replayed states not refused"
# (a real state lost on the link makes the next few held until they confirm the loss: those are
# counted as states_held_confirmed; none else may be held)
assert c["states_seq_held"] == c["states_held_confirmed"] and c["seq_jumps_adopted"] == 0
assert c["initialisations"] == 1, "a forged or replayed state re-initialised the controller"
assert forged >= 400, "the injector did not record its forged commands"
assert hits == 0, f"{hits} plant states at a forged command's position: it was applied"
timing.check(p["watchdog_trips"] <= stalls_on(stalls, 1),
             f"the loop stalled into the watchdog: {p['watchdog_trips']} trips, "
             f"{stalls_on(stalls, 1)} machine stalls on cpu1")
share = p["ticks_on_time"] / max(engaged, 1)
timing.check(share >= 0.95, f"deadlines not kept: {100 * share:.2f}% of {engaged} engaged ticks "
             f"on time ({p['deadline_misses']} misses), < 95%")
timing.finish()
PY
