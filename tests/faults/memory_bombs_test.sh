#!/usr/bin/env bash
# Memory that stays bounded under attack (issue 24, item 3). A stranger sends (augtask-attack)
# two 256 MB LCM messages whole but for their last fragment, 65,000-byte fragments on the state
# channel (page-bomb: a reassembling receiver writes every page), then 800,000 distinct channel
# names (junk-channels). Before, with LCM's receive path in every process: +256 MB resident per
# process during the bombs, +86-87 MB for the names, never released. The project's processes
# now receive with their own socket (transport/udpm_receiver.h): fragments are dropped unread,
# unknown channels are not remembered; so does the run's logger (augtask-logger, as scripts/run
# starts it). With AUGTASK_TEST_LOGGER=lcm-logger the logger is LCM's own lcm-logger, which only
# has to survive (its growth is printed: the "before" figure of docs/validation.md).
# Functional only (plain asserts): every process alive after each attack and ending normally
# on SIGINT (0 or 130);
# VmRSS of the plant, the controller, the live renderer and augtask-logger at most 16 MB above
# its own figure before the attacks (sampled every 0.25 s during each attack); the logger's and
# the renderer's in the normal build only (ASan's quarantine holds the buffers they free).
source "$(dirname "$0")/lib.sh"
ATTACK=$BUILD/tools/augtask-attack
scenario=$SRC/scenarios/puma7_kinematic.yaml
url=$(url_for "$1")
procs=()
start_logger "$url"; procs+=("logger $logger")
"$BUILD/render/augtask-render" --scenario "$scenario" --lcm-url "$url" --out "$work/render" \
  --width 64 --height 48 --fps 5 --until 600 --idle-timeout 5 --wait-timeout 20 --quiet \
  > "$work/render.log" 2>&1 &
render=$!; procs+=("render $render")
# Runs until stopped below (a loaded machine may take long over the attacks).
start_plant "$scenario" "$url" 600; procs+=("plant $plant")
start_controller "$scenario" "$url"; procs+=("controller $controller")
wait_for_plant_control granted
wait_for_frames "$work/render" 3 60  # the renderer's steady set comes with its first frames
label=before
for i in $(seq 8); do memory; sleep 0.25; done
alive
attack page-bomb
attack junk-channels --count 800000 --rate 50000 --duration 30
label=after; memory
# Stopped early on SIGINT (the run is as long as the attacks take): 0, or 130 for "stopped".
for entry in "render $render" "plant $plant" "controller $controller"; do
  set -- $entry
  kill -INT "$2"; rc=0; wait "$2" || rc=$?
  [ $rc = 0 ] || [ $rc = 130 ] || fail "$1 exited $rc on SIGINT: $(tail -3 "$work/$1.log")"
done
stop_logger
cat "$work/attack.log" "$work/logger.log"
# The log the bombs went past is a well-formed run log (what scripts/run then converts).
[ "${AUGTASK_TEST_LOGGER:-}" = lcm-logger ] || to_csv "$scenario"
$PY - "$work" "${AUGTASK_TEST_LOGGER:-augtask-logger}" "$(sanitized_build)" <<'PY'
import sys
w, logger, sanitized = sys.argv[1], sys.argv[2], sys.argv[3] == "1"
# Printed, not bounded: LCM's lcm-logger (its growth is the "before" figure); under ASan the
# logger and the renderer, which allocate and free as they go (the logger's writes, a frame's
# PNG): ASan's quarantine keeps what they free (up to 256 MB), so their RSS is not theirs there.
unbounded = ({"logger"} if logger == "lcm-logger" else set()) | ({"logger", "render"} if sanitized else set())
mem = {}
for line in open(f"{w}/memory.txt"):
    label, name, rss, _ = line.split()
    mem.setdefault(name, {}).setdefault(label, []).append(int(rss))
for name, by in sorted(mem.items()):
    rss0 = max(by["before"]); peak = max(r for v in by.values() for r in v)
    per_mode = ", ".join(f"{m} {(max(v) - rss0) / 1024:+.1f} MB" for m, v in by.items() if m != "before")
    print(f"{name}: VmRSS {rss0 / 1024:.1f} MB before; growth {per_mode}")
    if name not in unbounded:
        assert peak - rss0 <= 16 * 1024, f"{name}: resident memory grew by {(peak - rss0) / 1024:.1f} MB"
PY
