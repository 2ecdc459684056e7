#!/usr/bin/env bash
# The timing verdict of the process tests (timing.py) on a real run: realtime_test.sh with its
# controller made late on purpose (AUGTASK_TEST_LATE_LOOP=1: stopped 4 ms in every 20 ms), judged
#   skip  against a fake noisy baseline (5 % of wake-ups >= 1 ms late): must exit 77 with
#         "SKIP:", the measured baseline and the missed check named, its functional checks passed;
#   fail  against a fake quiet baseline (0 %): must exit 1 naming the missed timing check.
# usage: timing_verdict_test.sh skip|fail PORT
source "$(dirname "$0")/lib.sh"
mode=${1:?usage: timing_verdict_test.sh skip|fail PORT}
port=${2:?usage: timing_verdict_test.sh skip|fail PORT}
case "$mode" in
  skip) rate=0.05 want=77 ;;
  fail) rate=0 want=1 ;;
  *) fail "mode must be skip or fail, not $mode" ;;
esac
$PY "$SRC/tests/processes/timing.py" fake "$rate" "$work/baseline.hist"
rc=0
AUGTASK_TEST_LATE_LOOP=1 AUGTASK_FAKE_BASELINE=$work/baseline.hist \
  bash "$SRC/tests/processes/realtime_test.sh" "$port" > "$work/out.log" 2>&1 || rc=$?
cat "$work/out.log"
[ "$rc" -eq "$want" ] || fail "realtime_test.sh exited $rc with a late loop and a fake $mode baseline, not $want"
grep -q "only .* of states answered before the next tick" "$work/out.log" ||
  fail "the late loop's missed deadlines were not named"
grep -q "fake baseline" "$work/out.log" || fail "the baseline judged against was not printed"
if [ "$mode" = skip ]; then
  grep -q "^SKIP: timing not judged" "$work/out.log" || fail "no SKIP line"
else
  grep -q "^FAIL: timing on a quiet machine" "$work/out.log" || fail "no FAIL line for the timing"
fi
echo "timing verdict ($mode): realtime_test.sh exited $rc as it should"
