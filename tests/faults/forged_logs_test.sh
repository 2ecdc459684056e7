#!/usr/bin/env bash
# Forged logs: every reader of a log (augtask-log2csv, augtask-render --log) rejects a malformed
# event with exactly "PROGRAM: error: FILE: event N at byte B: PROBLEM", exits 1 and writes no
# output at all (no CSV, no frame, no folder). The logs are forged from a good one by
# forge_log.py, which also says where the reader must stop. No LCM network is used.
source "$(dirname "$0")/../processes/lib.sh"
scenario=$SRC/scenarios/planar2_line.yaml
good=$work/good.lcm
"$BUILD/tests/render/augtask-render-test-log" --scenario "$scenario" --out "$good" --duration 0.1
log2csv() {  # log out_dir
  "$BUILD/tools/augtask-log2csv" --scenario "$scenario" --log "$1" --csv "$2/run.csv" \
    --states-csv "$2/states.csv" --commands-csv "$2/commands.csv" \
    --plant-status-csv "$2/plant_status.csv"
}
render() {  # log out_dir
  "$BUILD/render/augtask-render" --scenario "$scenario" --log "$1" --out "$2/render" --quiet \
    --width 64 --height 48 --msaa 0
}
# The good log goes through both, so that the checks below can tell success from failure.
mkdir "$work/ok"
log2csv "$good" "$work/ok" > /dev/null || fail "log2csv rejected the good log"
render "$good" "$work/ok" > /dev/null || fail "render rejected the good log"
[ -s "$work/ok/run.csv" ] && [ -s "$work/ok/states.csv" ] && [ -n "$(ls "$work/ok/render/frames")" ] ||
  fail "the good log gave no output"

check() {  # reader kind log N B problem
  local reader=$1 kind=$2 log=$3 want="augtask-$1: error: $3: event $4 at byte $5: $6"
  local out=$work/out_${reader}_$kind err status=0
  mkdir "$out"
  err=$("$reader" "$log" "$out" 2>&1 > /dev/null) || status=$?
  [ "$status" -eq 1 ] || fail "$reader $kind: exit $status, not 1: $err"
  [ "$(wc -l <<< "$err")" -eq 1 ] || fail "$reader $kind: more than one line: $err"
  [ "${err:0:${#want}}" = "$want" ] || fail "$reader $kind: message '$err', want '$want...'"
  [ -z "$(ls -A "$out")" ] || fail "$reader $kind: partial output: $(ls -A "$out")"
  echo "ok ($reader, $kind): $err"
  last_err=$err
}
for kind in int32max truncated bad_sync negative_data_length negative_channel_length channel_nul \
            channel_nonprintable number_backwards time_backwards; do
  read -r n b problem <<< "$($PY "$SRC/tests/faults/forge_log.py" "$kind" "$good" "$work/$kind.lcm")"
  for reader in log2csv render; do check "$reader" "$kind" "$work/$kind.lcm" "$n" "$b" "$problem"; done
done
[ "$(stat -c %s "$work/int32max.lcm")" -eq 105 ] || fail "the INT32_MAX log is not the 105-byte file"
# Two valid states 10^12 us apart: render refuses the 3e7 frames (at once, not after a loop);
# log2csv has no frame clock and converts the log.
read -r n b problem <<< "$($PY "$SRC/tests/faults/forge_log.py" gap "$good" "$work/gap.lcm")"
start=$(date +%s%N)
check render gap "$work/gap.lcm" "$n" "$b" "$problem"
elapsed_ms=$(( ($(date +%s%N) - start) / 1000000 ))
grep -qF "beyond the cap of 3600 s of sim time (108000 frames)" <<< "$last_err" ||
  fail "render's gap message does not give the cap: $last_err"
[ "$elapsed_ms" -lt 20000 ] || fail "render took $elapsed_ms ms to refuse the gap"
# A state at 2^62 us: its frame slots would overflow int64; an error, not a wrapped count.
read -r n b problem <<< "$($PY "$SRC/tests/faults/forge_log.py" huge_time "$good" "$work/huge.lcm")"
check render huge_time "$work/huge.lcm" "$n" "$b" "$problem"
mkdir "$work/gap_csv"
log2csv "$work/gap.lcm" "$work/gap_csv" > /dev/null || fail "log2csv rejected the gap log"
echo "ok: the 10^12 us gap refused by render in $elapsed_ms ms, converted by log2csv"
# A log that is missing or a directory: exit 1, the message names it, no output.
mkdir "$work/a_directory.lcm"
for bad in "$work/none.lcm" "$work/a_directory.lcm"; do
  for reader in log2csv render; do
    out=$work/out_${reader}_$(basename "$bad"); mkdir "$out"; status=0
    err=$("$reader" "$bad" "$out" 2>&1 > /dev/null) || status=$?
    [ "$status" -eq 1 ] || fail "$reader $bad: exit $status, not 1: $err"
    grep -qF -- "$bad" <<< "$err" || fail "$reader $bad: message does not name it: $err"
    [ -z "$(ls -A "$out")" ] || fail "$reader $bad: partial output: $(ls -A "$out")"
    echo "ok ($reader, $(basename "$bad")): $err"
  done
done
