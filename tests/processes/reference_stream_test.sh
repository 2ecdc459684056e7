#!/usr/bin/env bash
# A live reference (docs/scenario.md "Reference stream"): the worked example's arm in realtime
# mode (scripts/run), its tool's x and z streamed by examples/python/figure_eight.py for 6 s,
# while a forger sends garbage reference_t messages of every kind. Checks, from the run's CSV
# and the controller's summary. Functional (plain asserts, first; they hold on a loaded machine):
#   - the run completed (scripts/run exit 0, or 4 for a bound exceeded: judged below as timing);
#   - the tool's path spans the figure-eight (width 2A, height A: the extremes are where the
#     curve slows to a stop, so a loop that lags still reaches them);
#   - the desired value never jumped (each tick's step <= max_rate * period);
#   - after the publisher stopped, the target held still to the end (a stale episode counted);
#   - the controller took >= 90% of the publisher's messages;
#   - every kind of forged message was rejected, counted under its reason, and none moved the arm.
# Timing, judged against the machine's own baseline (lib.sh's stall probe over the run,
# timing.py) and skipped (77) with it on a machine too noisy to hold it:
#   - every point of the tool's x-z path within bounds.max_e_pos of the published curve;
#   - augtask-report found the scenario's bounds met (scripts/run exit 0, passing rows).
# A machine stall (the priority-99 probe of lib.sh sees a CPU stopped > 40 ms) stops the plant
# and the controller while the publisher's curve runs on in wall time: the path may then leave
# the curve by up to the curve's top speed times the stall, and that much is allowed (printed).
# usage: reference_stream_test.sh PORT
source "$(dirname "$0")/lib.sh"
scenario=$SRC/examples/python/arm7_figure_eight.yaml
url=$(url_for "$1")
export PYTHONPATH="$BUILD/python:$BUILD/lcm:$PYTHONPATH"  # (lib.sh put timing.py on it)
start_stall_probe
"$SRC/scripts/run" "$scenario" --mode realtime --lcm-url "$url" --out "$work/run" --no-render --quiet \
  > "$work/run.out" 2>&1 &
run=$!
$PY "$SRC/examples/python/figure_eight.py" "$scenario" --build "$BUILD" --lcm-url "$url" \
  --duration 6 > "$work/publisher.log" 2>&1 &
publisher=$!
# The forger: after the publisher has started, 40 rounds of one message of each bad kind.
$PY - "$url" > "$work/forger.log" 2>&1 <<'PY' &
import math, os, sys, time
import lcm
from augtask_msgs import joint_state_t, reference_t
lc = lcm.LCM(sys.argv[1])
seen = {}
sub = lc.subscribe("augtask/state", lambda c, d: seen.setdefault("session", joint_state_t.decode(d).session_id))
lc.subscribe("augtask/reference", lambda c, d: seen.setdefault("first", reference_t.decode(d)))
deadline = time.time() + 30
while ("session" not in seen or "first" not in seen) and time.time() < deadline:
    lc.handle_timeout(50)
assert "first" in seen, "no publisher seen"
first = seen["first"]
def msg(**kw):
    m = reference_t()
    m.session_id, m.num_rows, m.seq, m.has_rate = seen["session"], 2, 10**9, 1
    m.auth_tag = bytes(32)
    m.value[0], m.value[1] = first.value[0], first.value[1]
    for k, v in kw.items():
        if k in ("v0", "v1"):
            m.value[int(k[1])] = v
        elif k == "r0":
            m.rate[0] = v
        else:
            setattr(m, k, v)
    return m.encode()
kinds = {
    "decode": lambda: os.urandom(57),
    "wrong_source": lambda: msg(session_id=seen["session"] + 1, publisher_id=99),
    "row_count": lambda: msg(num_rows=3),
    "non_finite": lambda: msg(v0=math.nan),
    "out_of_bounds": lambda: msg(v1=first.value[1] + 0.5),
    "rate_too_high": lambda: msg(r0=5.0),
    "old_seq": lambda: msg(seq=1),  # the publisher is far past seq 1 by now
}
time.sleep(1.0)
sent = {k: 0 for k in kinds}
for _ in range(40):
    for k, make in kinds.items():
        lc.publish("augtask/reference", make())
        sent[k] += 1
    time.sleep(0.05)
print("forged", " ".join(f"{k}={v}" for k, v in sent.items()))
PY
forger=$!
wait $forger || fail "forger: $(cat "$work/forger.log")"
wait $publisher || fail "publisher: $(cat "$work/publisher.log")"
rc=0; wait $run || rc=$?
stop_stall_probe
cat "$work/publisher.log" "$work/forger.log"
# (4: a scenario bound was exceeded, a timing check below; anything else is a failed run.)
[ $rc -eq 0 ] || [ $rc -eq 4 ] || fail "scripts/run exit $rc: $(tail -5 "$work/run.out")"
cat "$work/run/report.md"
"$BUILD/tools/augtask-scenario" --json "$scenario" > "$work/scenario.json"
$PY - "$work/scenario.json" "$work/run/run.csv" "$work/run/controller_summary.json" \
  "$work/publisher.log" "$work/forger.log" "$work/stalls.hist" "$work/run/report.md" $rc <<'PY'
import csv, json, math, re, sys
import numpy as np
from stalls import describe
from timing import TimingChecks
s = json.load(open(sys.argv[1]))
rows = list(csv.DictReader(open(sys.argv[2])))
c = json.load(open(sys.argv[3]))
pub = open(sys.argv[4]).read()
forged = dict(kv.split("=") for kv in re.search(r"forged (.*)", open(sys.argv[5]).read()).group(1).split())
A = 0.05  # figure_eight.py's default amplitude (m)
period = float(re.search(r"period ([0-9.]+) s", pub).group(1))
# The curve's top speed, at its crossing: |d/dt (A sin wt, A/2 sin 2wt)| <= A w sqrt(2).
v_max = A * (2 * math.pi / period) * math.sqrt(2)
timing = TimingChecks(sys.argv[6])
stalls = timing.stalls
print(describe(stalls))
longest_stall_s = max((m for n, m in zip(stalls["episodes"], stalls["max_us"]) if n > 0), default=0) / 1e6
allowance = v_max * longest_stall_s
bound = s["bounds"]["max_e_pos"]
max_step = [r * s["solver"]["period"] for r in s["reference_stream"]["max_rate"]]
t = np.array([float(r["t"]) for r in rows])
x, z = (np.array([float(r[k]) for r in rows]) for k in ("x_x", "x_z"))
xd, zd = (np.array([float(r[k]) for r in rows]) for k in ("xd_x", "xd_z"))
cx, cz = xd[0], zd[0]
# Distance of every tool point to the published curve (dense in theta: 1e-6 m resolution).
theta = np.linspace(0, 2 * np.pi, 200001)
cu, cv = cx + A * np.sin(theta), cz + 0.5 * A * np.sin(2 * theta)
worst = 0.0
for k in range(0, len(t), 5):
    worst = max(worst, float(np.min(np.hypot(cu - x[k], cv - z[k]))))
width, height = x.max() - x.min(), z.max() - z.min()
steps = (np.abs(np.diff(xd)).max(), np.abs(np.diff(zd)).max())
moving = np.flatnonzero((np.abs(np.diff(xd)) > 0) | (np.abs(np.diff(zd)) > 0))
t_last_move = t[moving[-1] + 1] if len(moving) else 0.0
held_s = t[-1] - t_last_move
published = int(re.search(r"published (\d+) messages", pub).group(1))
print(f"figure-eight: {len(t)} ticks; tool path within {worst:.3g} m of the curve (bound {bound} m); "
      f"spans {width:.4f} x {height:.4f} m (A = {A}); max step of x_d {steps[0]:.3g}, {steps[1]:.3g} m "
      f"(limit {max_step[0]:.3g}); held for the last {held_s:.2f} s; accepted {c['reference_accepted']} "
      f"of {published} published; rejected {c['reference_rejected']}: " +
      ", ".join(f"{k} {c['reference_rejected_' + k]}/{v}" for k, v in forged.items()) +
      f"; stale episodes {c['reference_stale_episodes']}; max |e_pos| {c['max_e_pos_m']:.3g} m")
if allowance > 0:
    print(f"machine stall of {longest_stall_s * 1e3:.1f} ms: the path may lag the curve by "
          f"{v_max:.3f} m/s x {longest_stall_s * 1e3:.1f} ms = {allowance:.4f} m more")
# Functional.
assert width >= 1.95 * A and height >= 0.95 * A, "the path does not span the figure-eight"
assert steps[0] <= max_step[0] * (1 + 1e-9) and steps[1] <= max_step[1] * (1 + 1e-9), "x_d jumped"
assert held_s >= 2.0, f"x_d moved until {held_s:.2f} s before the end: no hold after the stream stopped"
assert c["reference_stale_episodes"] >= 1, "no stale episode counted"
assert c["reference_accepted"] >= 0.9 * published, "the controller took too few of the publisher's messages"
for k, v in forged.items():
    n = c["reference_rejected_" + k]
    assert 1 <= n <= int(v), f"rejected {k}: {n} of {v} sent"
# Timing.
report = open(sys.argv[7]).read()
timing.check(worst <= bound + allowance,
             f"the tool left the figure-eight by {worst} m > {bound} m + {allowance:.4f} m for machine stalls")
exceeded = [l for l in report.splitlines() if "FAIL (bound)" in l]
timing.check(sys.argv[8] == "0" and not exceeded,
             f"augtask-report: a scenario bound was exceeded (scripts/run exit {sys.argv[8]}): "
             + " ".join(exceeded))
timing.check(re.search(r"bounds.max_e_pos .* pass", report) is not None,
             "no passing max_e_pos row in report.md")
timing.finish()
PY
