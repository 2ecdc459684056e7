#!/usr/bin/env bash
# Hostile files (issue 24, the file half): meshes of 2 and 4 GB (sparse), a URDF nested 100,000
# deep, a URDF of a million links (and one of 20,000 under the size bound), a FIFO and /dev/zero
# as the URDF, key files that are a FIFO or group-readable/-writable, duplicate keys, an unsafe
# or non-UTF-8 name, a 200 MB scenario (sparse). Every one: exit 1 with a message naming the
# file and the limit, within the test's timeout (a hang is killed and fails), never 134/139.
# All functional (exit codes, messages); the files are written by hostile_files.py.
source "$(dirname "$0")/lib.sh"
url=$(url_for "$1")
F=$work/files
$PY "$SRC/tests/faults/hostile_files.py" "$SRC" "$F"
cp "$F/dup_epsilon.yaml" "$F/scenario200m.yaml"; truncate -s 200M "$F/scenario200m.yaml"
P=(--lcm-url "$url" --no-mlock --rt-priority 0 --cpu -1 --quiet)
SCEN=$BUILD/tools/augtask-scenario
PLANT=$BUILD/plant/augtask-plant
CTRL=$BUILD/controller/augtask-controller
OFFLINE=$BUILD/controller/augtask-offline
good=$SRC/scenarios/planar2_line.yaml
expect() {  # name exit message-part command...
  local name=$1 want=$2 part=$3 out rc=0; shift 3
  out=$(timeout -s KILL 30 "$@" 2>&1 < /dev/null) || rc=$?
  [ "$rc" -eq "$want" ] || fail "$name: exit $rc (expected $want): $(tail -3 <<< "$out")"
  grep -qF -- "$part" <<< "$out" || fail "$name: the message lacks '$part': $(tail -3 <<< "$out")"
  echo "ok $name (exit $rc): $(grep -F -- "$part" <<< "$out" | head -1 | cut -c1-220)"
}
for size in 4g 2g; do
  expect "mesh$size plant" 1 "above the limit of 268435456 bytes (256 MiB) for this kind of file (mesh)" \
    "$PLANT" --scenario "$F/mesh$size.yaml" "${P[@]}" --mode realtime --duration 0.2
done
deep="$F/deep.urdf: the URDF nests elements more than 64 deep"
expect "deep scenario" 1 "$deep" "$SCEN" "$F/deep.yaml"
expect "deep plant" 1 "$deep" "$PLANT" --scenario "$F/deep.yaml" "${P[@]}" --mode realtime --duration 0.2
expect "deep controller" 1 "$deep" "$CTRL" --scenario "$F/deep.yaml" "${P[@]}" --duration 0.2
expect "deep offline" 1 "$deep" "$OFFLINE" --scenario "$F/deep.yaml"
expect "1e6 links scenario" 1 "$F/links1m.urdf: $(stat -c %s "$F/links1m.urdf") bytes, above the limit of 8388608 bytes (8 MiB)" \
  "$SCEN" "$F/links1m.yaml"
expect "20000 links plant" 1 "$F/links20k.urdf: the URDF has more than 4096 <link> elements" \
  "$PLANT" --scenario "$F/links20k.yaml" "${P[@]}" --mode realtime --duration 0.2
for b in "$SCEN" "$PLANT --mode realtime --duration 0.2 ${P[*]} --scenario"; do
  expect "FIFO URDF $(basename "${b%% *}")" 1 "$F/fifo.urdf: is a FIFO (named pipe), not a regular file (URDF)" \
    $b "$F/fifo_urdf.yaml"
  expect "/dev/zero URDF $(basename "${b%% *}")" 1 "/dev/zero: is a character device, not a regular file (URDF)" \
    $b "$F/dev_zero_urdf.yaml"
done
for b in "$PLANT --mode realtime" "$CTRL"; do
  expect "FIFO key $(basename "${b%% *}")" 1 "$F/key_fifo: auth key: is a FIFO (named pipe), not a regular file" \
    $b --scenario "$good" "${P[@]}" --duration 0.2 --auth-key "$F/key_fifo"
  for mode in 0640 0660; do
    expect "key $mode $(basename "${b%% *}")" 1 "$F/key$mode: auth key: permissions $mode let the group or other users use it" \
      $b --scenario "$good" "${P[@]}" --duration 0.2 --auth-key "$F/key$mode"
  done
done
expect "duplicate duration" 1 "$F/dup_duration.yaml: key 'duration' is given twice: lines 34 and 35" \
  "$SCEN" --get duration "$F/dup_duration.yaml"
expect "duplicate epsilon plant" 1 "$F/dup_epsilon.yaml: key 'solver.epsilon' is given twice: lines 28 and 29" \
  "$PLANT" --scenario "$F/dup_epsilon.yaml" "${P[@]}" --mode realtime --duration 0.2
for n in dotdot slash; do
  expect "name $n" 1 "$F/name_$n.yaml: key 'name': must be a safe file name" "$SCEN" "$F/name_$n.yaml"
done
expect "non-UTF-8 name --json" 1 "$F/name_latin1.yaml: key 'name' (line 9): not valid UTF-8 text (byte 0xE9" \
  "$SCEN" --json "$F/name_latin1.yaml"
expect "non-UTF-8 description controller" 1 "$F/description_latin1.yaml: key 'description' (line 10): not valid UTF-8" \
  "$CTRL" --scenario "$F/description_latin1.yaml" "${P[@]}" --duration 0.2
expect "100 kB value" 1 "key 'description' (line 10): a value of 100000 bytes, above the limit of 4096 bytes" \
  "$SCEN" "$F/long_scalar.yaml"
expect "200 MB scenario" 1 "$F/scenario200m.yaml: 209715200 bytes, above the limit of 1048576 bytes (1 MiB) for this kind of file (scenario)" \
  "$SCEN" "$F/scenario200m.yaml"
expect "200 MB scenario plant" 1 "209715200 bytes, above the limit of 1048576 bytes (1 MiB)" \
  "$PLANT" --scenario "$F/scenario200m.yaml" "${P[@]}" --mode realtime --duration 0.2
# The good key (0600) still works: a short realtime plant run.
expect "key 0600 plant" 0 "" "$PLANT" --scenario "$good" "${P[@]}" --mode realtime --duration 0.2 --auth-key "$F/key0600"
