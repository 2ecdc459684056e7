#!/usr/bin/env bash
# Two scenario instances at once on different LCM URLs: neither sees the other's messages.
source "$(dirname "$0")/lib.sh"
"$SRC/scripts/run" "$SRC/scenarios/planar2_line.yaml" --mode lockstep --lcm-url "$(url_for "$1")" \
  --out "$work/a" --no-render --quiet &
a=$!
"$SRC/scripts/run" "$SRC/scenarios/puma7_kinematic.yaml" --mode lockstep --lcm-url "$(url_for "$2")" \
  --out "$work/b" --no-render --quiet &
b=$!
wait $a || fail "run a failed"
wait $b || fail "run b failed"
$PY - "$work" <<'PY'
import json, sys
for run, ticks in (("a", 4000), ("b", 6000)):
    s = json.load(open(f"{sys.argv[1]}/{run}/summary.json"))
    p, c = s["plant"], s["controller"]
    log = open(f"{sys.argv[1]}/{run}/log2csv.log").read()
    print(f"run {run}: {s['scenario']}: rejected by plant {p['rejected_commands']}, "
          f"rejected by controller {c['states_rejected']}, reinitialisations {c['initialisations']}; {log.strip()}")
    assert p["rejected_commands"] == 0 and c["states_rejected"] == 0, "saw the other run's messages"
    assert c["initialisations"] == 1 and c["ticks"] == ticks
    import re
    states = int(re.search(r"(\d+) states", log).group(1))
    # The log on this URL never holds more than this run's own states (none of the other's).
    assert states <= ticks + 1, f"{states} states logged for {ticks + 1} published"
PY
