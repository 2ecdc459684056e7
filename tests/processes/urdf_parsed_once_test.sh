#!/usr/bin/env bash
# The URDF is read once per process: the scenario loader parses it into the chain, and the
# solver, the checks and the summaries build from that chain (Scenario::chain). Counted from the
# outside: strace's openat calls on the URDF by augtask-controller (a short lockstep run beside a
# plant) and by augtask-offline. The plant's count is printed (MuJoCo's model and the servo's
# inertias read the file again for what the chain does not hold).
# All checks are functional: lockstep has no deadlines.
source "$(dirname "$0")/lib.sh"
command -v strace > /dev/null || fail "strace missing: scripts/setup installs it"
# LeakSanitizer cannot run under ptrace (the sanitizer build): leaks are checked by every other test.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
scenario=$SRC/scenarios/puma7_artificial.yaml
urdf=$(realpath "$SRC/models/puma7.urdf")
url=$(url_for "$1")
opens() {  # strace-file: successful opens of the URDF
  grep -E "open(at)?\(.*\"[^\"]*puma7\.urdf\"" "$1" | grep -vc -- "= -1 " || true
}
strace -f -qq -e trace=open,openat -o "$work/plant.strace" \
  "$BUILD/plant/augtask-plant" --scenario "$scenario" --lcm-url "$url" --mode lockstep \
  --duration 0.2 --quiet > "$work/plant.log" 2>&1 &
plant=$!
strace -f -qq -e trace=open,openat -o "$work/controller.strace" \
  "$BUILD/controller/augtask-controller" --scenario "$scenario" --lcm-url "$url" --duration 0.2 \
  > "$work/controller.log" 2>&1 || fail "controller: $(cat "$work/controller.log")"
wait $plant || fail "plant exited non-zero: $(cat "$work/plant.log")"
strace -f -qq -e trace=open,openat -o "$work/offline.strace" \
  "$BUILD/controller/augtask-offline" --scenario "$scenario" --csv "$work/run.csv" --quiet \
  > "$work/offline.log" 2>&1 || fail "offline: $(cat "$work/offline.log")"
c=$(opens "$work/controller.strace"); o=$(opens "$work/offline.strace"); p=$(opens "$work/plant.strace")
echo "opens of $urdf: controller $c, augtask-offline $o, plant $p"
[ "$c" -eq 1 ] || fail "the controller read its URDF $c times (want 1): $(grep puma7.urdf "$work/controller.strace")"
[ "$o" -eq 1 ] || fail "augtask-offline read its URDF $o times (want 1): $(grep puma7.urdf "$work/offline.strace")"
echo "urdf_parsed_once: ok"
