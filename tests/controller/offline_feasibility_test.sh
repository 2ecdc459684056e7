#!/usr/bin/env bash
# The feasibility checks at load through augtask-offline (docs/scenario.md "Feasibility at
# load"): more rows than joints exits 1 naming the file and the key; a singular start (an elbow
# height constraint with the upper arm straight up) and a start inside the limits' margin run
# (exit 0) with a warning naming the key on stderr. No LCM. usage: offline_feasibility_test.sh
set -euo pipefail
SRC=${AUGTASK_SOURCE_DIR:?}
BUILD=${AUGTASK_BUILD:?}
work=$(mktemp -d /tmp/augtask-test.XXXXXX)
trap '[ -n "${KEEP_WORK:-}" ] || rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
base=$SRC/scenarios/puma7_artificial.yaml
q3_row='  - {component: q3, priority: constraint, reference: {type: constant, start: 0}}'
elbow_row='  - {component: z, link: link4, priority: constraint, reference: {type: constant}}'
make() {  # name, sed expressions...: the edited scenario, 0.2 s long
  local f=$work/$1.yaml; shift
  sed "$@" -e "s#\.\./models/#$SRC/models/#" -e 's/^duration: 6.0/duration: 0.2/' "$base" > "$f"
  echo "$f"
}
run() {  # expected exit code, scenario, texts stderr must hold...
  local want=$1 f=$2; shift 2
  rc=0
  "$BUILD/controller/augtask-offline" --scenario "$f" --csv "$work/out.csv" --quiet \
    > "$work/stdout" 2> "$work/stderr" || rc=$?
  [ "$rc" -eq "$want" ] || fail "exit $rc, not $want, for $f: $(cat "$work/stderr")"
  for text in "$f" "$@"; do
    grep -qF -- "$text" "$work/stderr" || fail "stderr lacks '$text': $(cat "$work/stderr")"
  done
  echo "ok: exit $rc: $(head -c 200 "$work/stderr")"
}
more=$(make more_rows -e "s/^$q3_row\$/$q3_row\n  - {component: q5, priority: constraint, reference: {type: constant}}/")
run 1 "$more" "augtask-offline: error:" "key 'tasks': 8 task rows on 7 joints"
elbow=$(make elbow_up -e "s/^$q3_row\$/$elbow_row/" -e 's/^claims: .*/claims: none/' \
  -e 's/^initial_q: .*/initial_q: [0, 0, 0, -3*pi\/8, 0, 0, 0]/')
run 0 "$elbow" "augtask-offline: warning:" "key 'initial_q': the start is singular" "link4.z"
margin=$(make in_margin -e 's/^initial_q: .*/initial_q: [0, -pi\/8, 0, -3.1, 0, 0, 0]/')
run 0 "$margin" "augtask-offline: warning:" "key 'initial_q[3]'" "inside solver.position_margin"
# The shipped case: no warning at all.
rc=0
"$BUILD/controller/augtask-offline" --scenario "$base" --csv "$work/ok.csv" --quiet 2> "$work/stderr" || rc=$?
[ "$rc" -eq 0 ] || fail "the shipped case exits $rc"
! grep -q "warning" "$work/stderr" || fail "the shipped case warns: $(cat "$work/stderr")"
echo "ok: the shipped case loads without a warning"
