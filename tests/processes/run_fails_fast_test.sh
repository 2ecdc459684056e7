#!/usr/bin/env bash
# scripts/run never hangs on a process that fails (functional, no timing bound on the run itself):
#  1. a plant that fails to load (a corrupt mesh: the scenario and its URDF check out, MuJoCo's
#     compiler refuses the file): scripts/run exits 1 within 2 s of the plant's exit, with the
#     plant's message on its console, and leaves no process of its own running;
#  2. Ctrl-C (SIGINT to scripts/run) while a realtime run goes on: exit 130 within 2 s, and the
#     plant, the controller and augtask-logger it started are gone.
# usage: run_fails_fast_test.sh PORT
source "$(dirname "$0")/lib.sh"
url=$(url_for "$1")
base=$SRC/examples/own_robot/arm7_circle.yaml
sed '/^render:/,$d' "$base" > "$work/good.yaml"
sed -i "s#urdf: arm7.urdf#urdf: $SRC/examples/own_robot/arm7.urdf#" "$work/good.yaml"
# The same arm with one mesh MuJoCo cannot read (a file named .stl holding text).
mkdir -p "$work/arm/meshes"
echo "this is not an STL file" > "$work/arm/meshes/broken.stl"
sed 's#package://fake_arm_description/meshes/collision/link1.stl#meshes/broken.stl#' \
  "$SRC/examples/own_robot/arm7.urdf" > "$work/arm/arm7.urdf"
sed "s#urdf: .*#urdf: $work/arm/arm7.urdf#" "$work/good.yaml" > "$work/broken.yaml"
"$BUILD/tools/augtask-scenario" --get name "$work/broken.yaml" > /dev/null ||
  fail "augtask-scenario refused the broken-mesh scenario: the test needs one only the plant refuses"

# 1. The plant fails at load.
rc=0
"$SRC/scripts/run" "$work/broken.yaml" --mode lockstep --lcm-url "$url" --out "$work/broken" \
  --no-render > "$work/broken.out" 2>&1 || rc=$?
cat "$work/broken.out"
[ "$rc" -eq 1 ] || fail "scripts/run exited $rc for a plant that failed to load, not 1"
grep -q "augtask-plant: error: .*broken.stl" "$work/broken.out" ||
  fail "the plant's message is not on scripts/run's console"
$PY - "$work/broken/plant.log" "$work/broken.out" <<'PY'
import os, sys
# Time from the plant's exit (its log's last write) to scripts/run's end (its output's).
gap = os.path.getmtime(sys.argv[2]) - os.path.getmtime(sys.argv[1])
print(f"scripts/run ended {gap:.2f} s after the plant's last word")
assert gap < 2.0, f"scripts/run took {gap:.2f} s after the plant failed (bound 2 s)"
PY
pgrep -f "239.255.76.67:$1" > /dev/null && fail "processes on $url left running: $(pgrep -af "239.255.76.67:$1")"
pgrep -f "augtask-logger.*239.255.76.67:$1" > /dev/null && fail "augtask-logger left running"

# 2. Ctrl-C during a realtime run.
sed 's/^duration: .*/duration: 60.0/' "$work/good.yaml" > "$work/long.yaml"
# As a terminal's Ctrl-C: SIGINT to scripts/run's whole process group (setsid: its own), with
# SIGINT's default action restored (a background job of a script starts with it ignored).
setsid $PY -c 'import os, signal, sys; signal.signal(signal.SIGINT, signal.SIG_DFL); os.execvp(sys.argv[1], sys.argv[1:])' \
  "$SRC/scripts/run" "$work/long.yaml" --mode realtime --lcm-url "$url" --out "$work/long" \
  --no-render > "$work/long.out" 2>&1 &
run=$!
for i in $(seq 100); do grep -q "t = 1 s" "$work/long/controller.log" 2>/dev/null && break; sleep 0.1; done
grep -q "t = 1 s" "$work/long/controller.log" || fail "the realtime run did not start: $(cat "$work/long.out")"
t0=$(date +%s.%N)
kill -INT -- -$run
rc=0; wait $run || rc=$?
dt=$(echo "$(date +%s.%N) - $t0" | bc)
cat "$work/long.out"
echo "Ctrl-C: scripts/run exited $rc after $dt s"
[ "$rc" -eq 130 ] || fail "scripts/run exited $rc on SIGINT, not 130"
[ "$(echo "$dt < 2.0" | bc)" = 1 ] || fail "scripts/run took $dt s to stop on SIGINT (bound 2 s)"
sleep 0.2
pgrep -f "239.255.76.67:$1" > /dev/null && fail "processes left running after Ctrl-C: $(pgrep -af "239.255.76.67:$1")"
pgrep -f "augtask-logger.*239.255.76.67:$1" > /dev/null && fail "augtask-logger left running after Ctrl-C"
echo "run_fails_fast: ok"
