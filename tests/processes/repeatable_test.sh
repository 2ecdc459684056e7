#!/usr/bin/env bash
# Lockstep is repeatable: two runs of the same scenario give byte-identical CSV.
# All checks are functional: lockstep has no deadlines (no timing checks, no stall probe).
source "$(dirname "$0")/lib.sh"
scenario=$SRC/scenarios/planar2_line.yaml
for i in 1 2; do
  "$SRC/scripts/run" "$scenario" --mode lockstep --lcm-url "$(url_for "$1")" --out "$work/run$i" --no-render --quiet
done
cmp "$work/run1/run.csv" "$work/run2/run.csv" || fail "two lockstep runs differ"
echo "two lockstep runs: identical ($(wc -l < "$work/run1/run.csv") lines)"
