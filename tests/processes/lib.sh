# Helpers for the process tests (sourced). Each test passes its own LCM port so that
# ctest -j2 never cross-talks.
set -euo pipefail
SRC=${AUGTASK_SOURCE_DIR:?}
BUILD=${AUGTASK_BUILD:?}
export AUGTASK_BUILD=$BUILD
export PATH="$BUILD/lcm/bin:$PATH"  # lcm-logger of the LCM 1.5.3 the build uses
PY=/usr/bin/python3
work=$(mktemp -d /tmp/augtask-test.XXXXXX)
trap 'kill $(jobs -p) 2>/dev/null || true; [ -n "${KEEP_WORK:-}" ] || rm -rf "$work"' EXIT
url_for() { echo "udpm://239.255.76.67:$1?ttl=0"; }
fail() { echo "FAIL: $*" >&2; exit 1; }
# 1 if $BUILD is the ASan + UBSan build (scripts/test --sanitize), else 0.
sanitized_build() {
  if grep -q "^AUGTASK_SANITIZE:BOOL=ON" "$BUILD/CMakeCache.txt"; then echo 1; else echo 0; fi
}
# The machine's own stalls during the test (see stalls.py): a priority-99 cyclictest on every
# CPU whose histogram ends at STALL_US, so that its overflows are the stalls longer than that.
# --laptop leaves /dev/cpu_dma_latency alone: the machine measured is the one the test runs on.
STALL_US=40000
start_stall_probe() {
  command -v cyclictest > /dev/null || fail "cyclictest not found (scripts/setup installs rt-tests)"
  cyclictest -q -m -S -p 99 -i 1000 --laptop -h $STALL_US --histfile="$work/stalls.hist" \
    > "$work/stall_probe.log" 2>&1 &
  stall_probe=$!
}
stop_stall_probe() {
  kill -TERM $stall_probe 2>/dev/null || true  # (a background job ignores SIGINT)
  wait $stall_probe 2>/dev/null || true
  [ -s "$work/stalls.hist" ] || fail "the stall probe wrote nothing: $(cat "$work/stall_probe.log")"
}
# Timing checks (timing.py): `from timing import TimingChecks` in a test's Python, judged against
# the probe above; such a test ends with TimingChecks.finish() and is registered with
# SKIP_RETURN_CODE 77.
export PYTHONPATH="$SRC/tests/processes${PYTHONPATH:+:$PYTHONPATH}"
# The loop made late on purpose, to show that a timing check still fails: with
# AUGTASK_TEST_LATE_LOOP=1 in the environment, make_late_if_asked PID stops that process for
# 4 ms every 20 ms (SIGSTOP/SIGCONT) until it exits, so about a fifth of its answers are late.
make_late_if_asked() {  # pid
  [ "${AUGTASK_TEST_LATE_LOOP:-0}" = 1 ] || return 0
  echo "AUGTASK_TEST_LATE_LOOP=1: stopping pid $1 for 4 ms every 20 ms"
  $PY - "$1" <<'PY' &
import os, signal, sys, time
pid = int(sys.argv[1])
try:
    while True:
        os.kill(pid, signal.SIGSTOP); time.sleep(0.004)
        os.kill(pid, signal.SIGCONT); time.sleep(0.016)
except ProcessLookupError:
    pass
PY
}
# Waits, on a machine of any speed, until FILE has COUNT (default 1) lines matching the grep
# pattern PATTERN (a process's log: the loop logs flush every 20 ms); fails after SECONDS, or as
# soon as PID (if given and not empty) has exited, naming WHAT.
wait_for_line() {  # file pattern seconds what [pid] [count]
  local deadline=$((SECONDS + $3)) n
  while n=$(grep -c -- "$2" "$1" 2>/dev/null) || true; [ "${n:-0}" -lt "${6:-1}" ]; do
    if [ -n "${5:-}" ] && ! kill -0 "$5" 2>/dev/null; then
      fail "$4: the process exited first: $(tail -5 "$1" 2>/dev/null)"
    fi
    [ $SECONDS -lt $deadline ] || fail "$4: not within $3 s: $(tail -5 "$1" 2>/dev/null)"
    sleep 0.01
  done
}
