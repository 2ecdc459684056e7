#!/usr/bin/env bash
# A dead plant's last state replayed at 100 Hz does not stop a new plant from being served
# (issue 24, item 2). Before, with a key: the replay (a repeat of the last accepted seq) reset
# the controller's silence timer, the new plant got 0 grants and held 4000 of 4000 ticks, the
# controller refused 4001 of its states as the wrong session. Now a repeat is no sign of life,
# and with a key the signed session_start orders plant runs: the new run's first state ends the
# old binding at once and the old run's replays are dropped (states_old_run). Run twice: with
# the key, and without (then the new plant is taken on after plant_silence, 0.5 s).
# Functional only (plain asserts): plant B was granted control once and ended with exit 0; the
# controller re-initialised on it; with the key, it refused the replays as an older run's and
# left the old run for the new one at once (newer_runs 1).
source "$(dirname "$0")/lib.sh"
ATTACK=$BUILD/tools/augtask-attack
scenario=$SRC/scenarios/puma7_kinematic.yaml
url=$(url_for "$1")
key=$work/k.key
head -c 32 /dev/urandom > "$key"; chmod 600 "$key"
run() {  # tag [--auth-key FILE]
  local tag=$1; shift
  start_plant "$scenario" "$url" 2 "$@"; local a=$plant
  mv_json() { mv "$work/plant.json" "$work/$tag-plant-$1.json"; mv "$work/plant.log" "$work/$tag-plant-$1.log"; }
  start_controller "$scenario" "$url" "$@"
  wait_for_plant_control granted
  # Replays until plant B is done (stopped then with SIGINT), however long B takes to start.
  "$ATTACK" --lcm-url "$url" --mode replay-last-state --rate 100 --duration 120 > "$work/$tag-attack.log" 2>&1 &
  local atk=$!
  wait $a || fail "$tag: plant A exited non-zero"
  mv_json a
  sleep 0.3  # the replay has started (it waits for 0.1 s of silence)
  start_plant "$scenario" "$url" 3 "$@"
  wait $plant || fail "$tag: plant B exited non-zero"
  mv_json b
  kill -INT $atk
  kill -0 $controller 2>/dev/null || fail "$tag: the controller stopped: $(tail -2 "$work/controller.log")"
  kill -INT $controller; wait $controller || fail "$tag: controller exited non-zero"
  mv "$work/controller.json" "$work/$tag-controller.json"
  wait $atk || fail "$tag: augtask-attack failed: $(cat "$work/$tag-attack.log")"
  cat "$work/$tag-attack.log"
}
run key --auth-key "$key"
run nokey
$PY - "$work" <<'PY'
import json, sys
w = sys.argv[1]
for tag in ("key", "nokey"):
    b = json.load(open(f"{w}/{tag}-plant-b.json")); c = json.load(open(f"{w}/{tag}-controller.json"))
    print(f"{tag}: plant B grants {b['control_grants']}, ticks holding {b['ticks_holding']} of {b['ticks']}; "
          f"controller: initialisations {c['initialisations']}, wrong session {c['states_wrong_session']}, "
          f"older run {c['states_old_run']}, newer runs {c['newer_runs']}, plant losses {c['plant_losses']}")
    assert b["control_grants"] == 1, f"{tag}: plant B was never granted control"
    assert b["ticks_holding"] < b["ticks"], f"{tag}: plant B held all its ticks"
    assert c["initialisations"] == 2, f"{tag}: the controller did not take plant B on"
    if tag == "key":
        assert c["newer_runs"] == 1, f"key: the controller did not leave the old run at once"
        # Plant B ran 3 s with the replays at 100 Hz beside it all along.
        assert c["states_old_run"] >= 100, "key: replays not refused as an older run's"
PY
