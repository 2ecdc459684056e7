#!/usr/bin/env bash
# Bad scenario files: each binary exits non-zero with a message naming file, key and value,
# before anything moves.
# All checks are functional: refusals before anything runs (no timing checks, no stall probe).
source "$(dirname "$0")/lib.sh"
base=$SRC/scenarios/puma7_artificial.yaml
check() {  # name, sed expression, expected text...
  local f=$work/$1.yaml; shift
  sed -e "$1" -e "s#\.\./models/#$SRC/models/#" "$base" > "$f"; shift
  for b in plant/augtask-plant controller/augtask-controller; do
    rc=0; out=$("$BUILD/$b" --scenario "$f" --lcm-url "$(url_for 7790)" 2>&1) || rc=$?
    [ "$rc" -eq 1 ] || fail "$b: exit $rc, not 1, for $f: $out"
    for want in "$f" "$@"; do
      grep -qF -- "$want" <<< "$out" || fail "$b: message lacks '$want': $out"
    done
  done
  echo "ok: $(head -1 <<< "$out")"
}
check missing '/^  epsilon:/d' "solver.epsilon" "missing"
check unknown 's/^  epsilon: 0.03/  epsilon: 0.03\n  epsilom: 7/' "solver.epsilom" "unknown key" "'7'"
check type 's/^  epsilon: 0.03/  epsilon: tiny/' "solver.epsilon" "must be a number" "'tiny'"
check range 's/^  epsilon: 0.03/  epsilon: -1/' "solver.epsilon" "must be > 0" "'-1'"
# Bad numbers (issue 12): each names the file, the key path and the value, never a bare
# 'stod' or 'bad conversion', and exits 1.
check pi 's/^initial_q: \[0,/initial_q: [".*pi",/' "key 'initial_q[0]': '.*pi' is not a number or a multiple of pi"
check complex_key 's/^  epsilon: 0.03/  epsilon: 0.03\n  ? [a, b]\n  : 1/' "key 'solver'" "complex YAML key" "'[a, b]'"
check map_number 's/^  epsilon: 0.03/  epsilon: {a: 1}/' "solver.epsilon" "must be a number" "'{a: 1}'"
check period 's/^  period: 0.001/  period: 1e-10/' "solver.period" "must be in [0.0001, 0.1] s (0.1 to 100 ms)" "'1e-10'"
check duration 's/^duration: 6.0/duration: 1e6/' "key 'duration'" "one day" "'1e+06'"
check watchdog 's/^  watchdog: 0.05/  watchdog: 1e9/' "plant.watchdog" "must be in [2 periods, 1] s" "'1e+09'"
check kp 's/kp: \[3000,/kp: [1e9,/' "plant.kp[0]" "must be in [0, 1e5] N·m/rad" "'1e+09'"
# Bad flags: exit 1 with the flag and its value.
good=$work/good.yaml
sed -e "s#\.\./models/#$SRC/models/#" "$base" > "$good"
flag() {  # binary, expected text, flags...
  local b=$1 want=$2; shift 2
  rc=0; out=$("$BUILD/$b" --scenario "$good" --lcm-url "$(url_for 7790)" "$@" 2>&1) || rc=$?
  [ "$rc" -eq 1 ] || fail "$b $*: exit $rc, not 1: $out"
  grep -qF -- "$want" <<< "$out" || fail "$b $*: message lacks '$want': $out"
  echo "ok: $b $*: $(head -1 <<< "$out")"
}
flag plant/augtask-plant "augtask-plant: error: --watchdog 1e+09: must be in [2 periods (0.002 s), 1] s" --watchdog 1e9
flag plant/augtask-plant "augtask-plant: error: --watchdog 0.001: must be in [2 periods" --watchdog 0.001
flag plant/augtask-plant "augtask-plant: error: --lockstep-timeout 0: must be in [0.01, 600] s" --lockstep-timeout 0
for b in plant/augtask-plant controller/augtask-controller; do
  name=$(basename "$b")
  flag "$b" "$name: error: --duration 0: must be in (0, 86400] s (one day)" --duration 0
  flag "$b" "$name: error: --duration -5: must be in (0, 86400] s" --duration -5
  flag "$b" "--rt-priority: Value 200 not in range 0 to 99" --rt-priority 200
  flag "$b" "--cpu: Value -2 not in range -1 to 1023" --cpu -2
  flag "$b" "--duration" --duration abc
done
flag render/augtask-render "--until: Value 1e9 not in range" --until 1e9
flag render/augtask-render "--idle-timeout: Value 0 not in range" --idle-timeout 0
