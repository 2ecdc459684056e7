#!/usr/bin/env bash
# Lockstep: plant + controller as two processes over real LCM reproduce the in-process ideal
# run (to 1e-9; in practice byte-identical) and meet every claim of the paper.
# All checks are functional: lockstep has no deadlines (no timing checks, no stall probe).
# usage: lockstep_test.sh SCENARIO PORT
source "$(dirname "$0")/lib.sh"
scenario=$SRC/scenarios/$1.yaml
"$SRC/scripts/run" "$scenario" --mode lockstep --lcm-url "$(url_for "$2")" --out "$work/run" --no-render --quiet
"$BUILD/controller/augtask-offline" --scenario "$scenario" --csv "$work/ideal.csv" --quiet
$PY - "$work/ideal.csv" "$work/run/run.csv" <<'PY'
import csv, sys
a = list(csv.reader(open(sys.argv[1]))); b = list(csv.reader(open(sys.argv[2])))
assert a[0] == b[0], "columns differ"
assert len(a) == len(b), f"rows differ: ideal {len(a)-1}, processes {len(b)-1}"
worst = max(abs(float(x) - float(y)) for ra, rb in zip(a[1:], b[1:]) for x, y in zip(ra, rb))
print(f"lockstep vs ideal: {len(a)-1} rows, max abs difference {worst:.3g}")
assert worst <= 1e-9, f"difference {worst} > 1e-9"
PY
# The claims about the weighting compare against plain DLS (w = 1), the ideal run of the same
# scenario (the lockstep processes reproduce it: the demo runs it through them).
"$BUILD/controller/augtask-offline" --scenario "$scenario" --solver-variant dls --csv "$work/dls.csv" --quiet
"$BUILD/tools/augtask-report" --scenario "$scenario" --csv "$work/run/run.csv" --dls-csv "$work/dls.csv"
