#!/usr/bin/env bash
# Late answers: the controller is alive but its commands arrive late. augtask-link relays
# between the plant's port and the controller's with 0.05 ms of delay and, for the last part of
# every second, 1.5 ms more (a congested link): every command sent in a burst misses its
# deadline, and the plant holds its last target meanwhile.
#  - 120 ms bursts: a late command is no command (the arm is not being controlled), so 50
#    states into each burst the plant brakes, counting the trip as one after late answers (not
#    silence); when the burst ends it resumes with the soft start, without a jump.
#  - 30 ms bursts: no trip; the first command after each gap catches up with the reference that
#    ran on meanwhile, and the plant ramps it with the soft start: no jump either.
#    (Gaps shorter than the plant's kSoftStartGap, as a machine stall makes, are only
#    rate-limited; they are not what this test is about.)
# Functional (plain asserts, first; the relay makes every command in a burst late by design, so
# none of these needs a fast machine): enough bursts while engaged; 120 ms: at least one hold
# per burst, late commands counted, every hold ended, no resume unramped; 30 ms: a soft start
# and a still gap per burst, the misses the bursts make, no jump; every process exits 0.
# Timing (timing.py, judged against both runs' stall probes together; the excuses per run): no
# trip beyond one per burst (120 ms) or any (30 ms) except as many as the machine's stalls, no
# trip of a late burst counted as silence beyond them, no hold outliving its burst by more than
# the bound (measured in states, i.e. time).
source "$(dirname "$0")/lib.sh"
scenario=$SRC/scenarios/puma7_kinematic.yaml
plant_url=$(url_for "$1")
controller_url=$(url_for "$2")
base=$work
trap 'kill $(jobs -p) 2>/dev/null || true; [ -n "${KEEP_WORK:-}" ] || rm -rf "$base"' EXIT
fifo=(chrt -f 70)  # the relay models a wire (as in scripts/two-hosts), where the machine allows
"${fifo[@]}" true 2>/dev/null || fifo=()
run_with_bursts() {  # burst length (ms): a 5.5 s realtime run into $base/<length>
  work=$base/$1
  mkdir -p "$work"
  start_logger "$plant_url"
  start_stall_probe
  "${fifo[@]}" "$BUILD/tools/augtask-link" --plant-url "$plant_url" --controller-url "$controller_url" \
    --delay-ms 0.05 --burst-ms 1.5 --burst-len-ms "$1" --burst-every-s 1 > "$work/link.log" 2>&1 &
  link=$!
  start_plant "$scenario" "$plant_url" 5.5
  start_controller "$scenario" "$controller_url"
  finish_run "$scenario"
  kill -TERM $link; wait $link || fail "augtask-link failed: $(cat "$work/link.log")"
  work=$base
}
run_with_bursts 120
run_with_bursts 30
merge_stall_probes "$work/stalls.hist" "$work/120/stalls.hist" "$work/30/stalls.hist"
$PY - "$work" "$(dirname "$0")" <<'PY'
import json, re, sys
w = sys.argv[1]
from stalls import machine_stalls, describe
from timing import TimingChecks
timing = TimingChecks(f"{w}/stalls.hist")  # the verdict's baseline: both runs
sys.path.insert(0, sys.argv[2])
from states import plant_states, steps_per_tick

def load(run, length_ms):
    p = json.load(open(f"{w}/{run}/plant.json"))
    rows = plant_states(f"{w}/{run}/states.csv", session=p["session_id"])
    start_us = int(re.search(r"start_us (\d+)", open(f"{w}/{run}/link.log").read()).group(1))
    engaged = next(r["wall"] for r in rows if not r["holding"])  # the first applied command
    last = rows[-1]["wall"]
    # The bursts [start + k s - length, start + k s): those wholly between engagement and the
    # end (with 80 ms to spare for a hold to end) must each show; those touching it may.
    bursts = [(start_us + k * 10**6 - length_ms * 1000, start_us + k * 10**6) for k in range(1, 12)]
    whole = sum(1 for a, b in bursts if a >= engaged and b + 80000 <= last)
    touching = sum(1 for a, b in bursts if b > engaged and a < last)
    steps = dict(steps_per_tick(rows))
    return p, rows, steps, machine_stalls(f"{w}/{run}/stalls.hist"), whole, touching

def line(name, p, stalls, whole, touching, steps):
    print(f"{name}: ticks {p['ticks']}, on time {p['ticks_on_time']}, misses {p['deadline_misses']}, "
          f"late commands {p['late_commands']}, watchdog trips {p['watchdog_trips']} "
          f"({p['watchdog_trips_late']} after late answers), soft starts after misses "
          f"{p['soft_starts_after_misses']}; bursts while engaged {whole} (touching: {touching}); "
          f"largest joint step per tick {max(steps.values()):.2e} rad; {describe(stalls)}")

# After a release the soft start ramps the joints' speed at 20 rad/s² from their speed in the
# state before it (zero after a hold's brakes; the held feed-forward after a gap of misses):
# how far any joint's step in the 500 ticks after each release goes beyond that envelope (one
# tick of slack for which state shows the first ramped target).
accel, dt = 20.0, 1e-3
def beyond_ramp(rows, steps, releases):
    over = 0.0
    for i in releases:
        v0, seq = max(abs(x) for x in rows[i - 1]["v"]), rows[i]["seq"]
        over = max([over] + [steps[seq + t] - (v0 + accel * (t + 2) * dt) * dt
                             for t in range(500) if seq + t in steps])
    return max(over, 0.0)

# 120 ms bursts: one hold each.
p, rows, steps, stalls, whole, touching = load("120", 120)
line("120 ms bursts", p, stalls, whole, touching, steps)
holds, releases, start = [], [], None
for i in range(1, len(rows)):
    a, b = rows[i - 1], rows[i]
    if b["holding"] and not a["holding"]:
        start = b["seq"]
    if a["holding"] and not b["holding"] and start is not None:
        holds.append(b["seq"] - start)
        releases.append(i)
over = beyond_ramp(rows, steps, releases)
print(f"  holds {holds} states; largest joint step beyond the soft start's ramp {over:.1e} rad")
excused = sum(stalls["episodes"])  # a machine stall > 40 ms may add a trip of its own
assert whole >= 4, "the run did not hold the bursts it should"
assert whole <= p["watchdog_trips"], f"{p['watchdog_trips']} holds for {whole} bursts: one missing"
assert p["late_commands"] >= 60 * whole, "late commands were not counted as late"
assert len(holds) == p["watchdog_trips"] - p["holding_at_exit"], "a hold did not end"
assert over <= 1e-9, "a resume was not ramped: a joint jumped"
timing.check(p["watchdog_trips"] <= touching + excused,
             f"expected one hold per burst: {p['watchdog_trips']} trips, {touching} bursts "
             f"touching the run, {excused} machine stalls (120 ms bursts)")
timing.check(p["watchdog_trips_late"] >= p["watchdog_trips"] - excused,
             f"a late burst counted as silence: {p['watchdog_trips_late']} of "
             f"{p['watchdog_trips']} trips after late answers, {excused} machine stalls")
# Each hold ends with its burst: 120 ms less the 50 before the trip, plus the last late
# packet's 1.55 ms, plus 10 ms for the relay's and the loop's wake-ups; a machine stall at the
# burst's end (the probe's longest) may delay it by as much.
bound = 120 - 50 + 2 + 10 + max(stalls["max_us"]) / 1e3
timing.check(max(holds) <= bound, f"a hold outlived its burst: {max(holds)} > {bound:.0f} states")

# 30 ms bursts: gaps of ~32 states, well short of the watchdog, each ended by a soft start. A
# gap shows as the arm standing still (the ideal servo keeps its last target) before it moves
# again. The plant ramps after 9 still states or more (kSoftStartGap = 10 states from one
# applied command to the next); the test checks every gap of 10 or more (one state of margin).
# The controller's first command after a gap catches up with the reference that ran on
# meanwhile; how fast the catching up peaks depends on the joints' speed where the burst falls.
p, rows, steps, stalls, whole, touching = load("30", 30)
line("30 ms bursts", p, stalls, whole, touching, steps)
still = lambda i: steps[rows[i]["seq"]] == 0.0 and not rows[i]["holding"]
gaps, releases, since = [], [], None  # since: seq of the last state that moved
for i in range(1, len(rows)):
    if still(i):
        continue
    if since is not None and rows[i - 1]["seq"] - since >= 10 and not rows[i]["holding"]:
        gaps.append(rows[i]["seq"] - since)
        releases.append(i)
    since = rows[i]["seq"]
over = beyond_ramp(rows, steps, releases)
print(f"  gaps {gaps} states; largest joint step beyond the soft start's ramp {over:.1e} rad")
excused = sum(stalls["episodes"])
assert whole >= 4, "the run did not hold the bursts it should"
assert p["soft_starts_after_misses"] >= whole, "a gap did not end with a soft start"
assert p["deadline_misses"] >= 25 * whole, "the bursts did not make the commands late"
assert len(gaps) >= whole, "a burst did not show as a gap"
assert over <= 1e-9, "a joint jumped when a gap of late answers ended"
timing.check(p["watchdog_trips"] <= excused,
             f"a 30 ms burst of late answers tripped the watchdog: {p['watchdog_trips']} trips, "
             f"{excused} machine stalls")
timing.finish()
PY
