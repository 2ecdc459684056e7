#!/usr/bin/env bash
# Two scenario instances at once on different LCM URLs: neither sees the other's messages.
# All checks are functional: lockstep has no deadlines (no timing checks, no stall probe).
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
import csv, json, sys
for run, ticks in (("a", 4000), ("b", 6000)):
    s = json.load(open(f"{sys.argv[1]}/{run}/summary.json"))
    p, c = s["plant"], s["controller"]
    log = open(f"{sys.argv[1]}/{run}/log2csv.log").read()
    print(f"run {run}: {s['scenario']}: rejected by plant {p['rejected_commands']}, "
          f"rejected by controller {c['states_rejected']}, reinitialisations {c['initialisations']}; {log.strip()}")
    assert p["rejected_commands"] == 0 and c["states_rejected"] == 0, "saw the other run's messages"
    assert c["initialisations"] == 1 and c["ticks"] == ticks
    # Every state logged on this URL is this run's plant's (none of the other's), and none is
    # beyond the run's ticks. The plant re-sends state 0 every 200 ms until the first answer
    # (a controller slow to start, as under ASan), so count distinct seqs, not rows.
    rows = list(csv.DictReader(open(f"{sys.argv[1]}/{run}/states.csv")))
    sessions = {int(r["session"]) for r in rows}
    seqs = {int(r["seq"]) for r in rows}
    assert sessions == {p["session_id"]}, f"states of sessions {sessions} logged, this run's is {p['session_id']}"
    assert len(seqs) <= ticks + 1 and max(seqs) <= ticks, f"{len(seqs)} distinct states logged for {ticks + 1} published"
PY
