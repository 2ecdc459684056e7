#!/usr/bin/env bash
# Bad scenario files: each binary exits non-zero with a message naming file, key and value,
# before anything moves.
source "$(dirname "$0")/lib.sh"
base=$SRC/scenarios/puma7_artificial.yaml
check() {  # name, sed expression, expected text...
  local f=$work/$1.yaml; shift
  sed -e "$1" -e "s#\.\./models/#$SRC/models/#" "$base" > "$f"; shift
  for b in plant/augtask-plant controller/augtask-controller; do
    if out=$("$BUILD/$b" --scenario "$f" --lcm-url "$(url_for 7790)" 2>&1); then fail "$b accepted $f"; fi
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
