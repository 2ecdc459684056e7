#!/usr/bin/env bash
# bench/mink_compare/mink_compare.py runs from one command and prints augtask's and mink's rows
# for both cases (docs/validation.md "Peer benchmark: mink"). Never downloads: --no-install,
# so without .deps/mink-1.3.0 (made by the script's first run by hand) it skips (exit 77).
# Functional only: the figures themselves are measurements, not checked here.
# usage: mink_compare_test.sh BUILD_DIR
set -euo pipefail
SRC=${AUGTASK_SOURCE_DIR:?}
rc=0
out=$(/usr/bin/python3 "$SRC/bench/mink_compare/mink_compare.py" --build "$1" --no-install 2>&1) || rc=$?
echo "$out"
[ "$rc" -eq 77 ] && exit 77
[ "$rc" -eq 0 ] || { echo "FAIL: exit $rc"; exit 1; }
for c in "line to 99.9 % of reach and back" "line 0.1 m beyond reach and back"; do
  for who in augtask mink; do
    grep -qF "$c" <<< "$(grep -E " $who +[0-9]" <<< "$out")" || { echo "FAIL: no $who row for '$c'"; exit 1; }
  done
done
[ "$(grep -cE "^ +ratio +[0-9]" <<< "$out")" -eq 2 ] || { echo "FAIL: not two time ratios"; exit 1; }
echo "ok: both cases, both solvers"
