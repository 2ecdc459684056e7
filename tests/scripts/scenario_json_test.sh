#!/usr/bin/env bash
# The one scenario loader for scripts: augtask-scenario prints every shipped scenario as JSON
# (the values the plant and the controller load), --get reads one value, and a bad file is
# the loader's clear error with exit 1.
set -euo pipefail
tool=$AUGTASK_BUILD/tools/augtask-scenario
for f in "$AUGTASK_SOURCE_DIR"/scenarios/*.yaml "$AUGTASK_SOURCE_DIR"/examples/own_robot/*.yaml; do
  "$tool" --json "$f" | /usr/bin/python3 -c '
import json, sys
d = json.load(sys.stdin)
assert d["name"] and d["tasks"] and d["solver"]["epsilon"] > 0, d
assert all(t["priority"] in ("end_effector", "constraint") for t in d["tasks"])
assert len(d["initial_q"]) == len(d["plant"]["kp"])
print("ok:", d["name"], len(d["tasks"]), "rows")'
done
[ "$("$tool" --get solver.epsilon "$AUGTASK_SOURCE_DIR/scenarios/puma7_artificial.yaml")" = "0.03" ]
[ "$("$tool" --get tasks.6.component "$AUGTASK_SOURCE_DIR/scenarios/puma7_artificial.yaml")" = "q3" ]
[ "$("$tool" --get lcm.url "$AUGTASK_SOURCE_DIR/scenarios/puma7_artificial.yaml")" = "udpm://239.255.76.67:7667?ttl=0" ]
bad=$(mktemp /tmp/augtask-scenario-json.XXXXXX.yaml)
trap 'rm -f "$bad"' EXIT
sed 's/  epsilon: 0.03/  epsilon: -1/' "$AUGTASK_SOURCE_DIR/scenarios/puma7_artificial.yaml" |
  sed "s#\.\./models/#$AUGTASK_SOURCE_DIR/models/#" > "$bad"
rc=0; msg=$("$tool" --json "$bad" 2>&1) || rc=$?
[ "$rc" -eq 1 ] || { echo "FAIL: exit $rc for a bad scenario"; exit 1; }
case "$msg" in *"$bad: key 'solver.epsilon': must be > 0"*) ;; *) echo "FAIL: message: $msg"; exit 1 ;; esac
rc=0; "$tool" --get nope "$AUGTASK_SOURCE_DIR/scenarios/puma7_artificial.yaml" 2>/dev/null || rc=$?
[ "$rc" -eq 1 ] || { echo "FAIL: --get of an unknown key exited $rc"; exit 1; }
echo "scenario_json: OK"
