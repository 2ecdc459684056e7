#!/usr/bin/env bash
# The plant's and the controller's 1 kHz loops allocate nothing, in the real binaries over real
# LCM: both run under the alloc_trace preload (every malloc/calloc/realloc/memalign, operator
# new included, counted per 100 ms since the process started, for the main thread, which is the
# loop of both, and for the others). The run includes the loop's rare events: the controller is
# stopped (SIGSTOP) for at least 120 ms and until the plant's watchdog holds, then resumed, so
# the plant holds and resumes and both print through their loop logs.
#
# All checks are functional; none depends on the machine keeping time. The steady window is
# taken from what the run says, not from the wall clock: the pair runs until stopped, the test
# watches the plant's 1 Hz plant_status_t and its log (each wait bounded), and the window opens
# once the loop has done 1000 engaged ticks (on time or missed) and closes before anything is
# stopped, after the watchdog's hold, the resume and 1000 more engaged ticks; it lasts at least
# 2 s. In it the loop threads must allocate nothing at all; that the trace saw the set-up's
# allocations before it shows it was counting. (The trace's buckets count from each process's
# start, known to lie between its launch and its first line: the window is shrunk by that
# uncertainty, so it never reaches into set-up or shutdown, and the stop lies inside it.)
# usage: rt_alloc_test.sh PORT [auth] [stream] [SERVO]: with "auth", both run with a shared key,
# so that every state and command is signed and verified on the loops (libsodium's crypto_auth);
# SERVO is the plant's --servo (default: the scenario's). With "stream", the run is the
# live-reference example (examples/python/arm7_figure_eight.yaml) with figure_eight.py publishing
# reference_t messages from before the window until after it, so the controller's reference
# callback and the stream's part of the tick run on the loop too; with "stream" and "auth",
# figure_eight.py signs them with the same key (in Python: hmac + hashlib) and the controller
# must accept them all.
source "$(dirname "$0")/lib.sh"
auth=() servo_args=() stream=0
scenario=$SRC/scenarios/puma7_kinematic.yaml
for arg in "${@:2}"; do
  if [ "$arg" = stream ]; then
    stream=1
    scenario=$SRC/examples/python/arm7_figure_eight.yaml
  elif [ "$arg" = auth ]; then
    head -c 32 /dev/urandom > "$work/key"; chmod 600 "$work/key"
    auth=(--auth-key "$work/key")
  else
    servo_args=(--servo "$arg")
  fi
done
url=$(url_for "$1")
trace=$BUILD/tests/libaugtask_alloc_trace.so
[ -f "$trace" ] || fail "$trace not built"
plant_cmd=("$BUILD/plant/augtask-plant" --scenario "$scenario" --lcm-url "$url" --mode realtime
  --forever "${servo_args[@]}" --summary-json "$work/plant.json" "${auth[@]}")
controller_cmd=("$BUILD/controller/augtask-controller" --scenario "$scenario" --lcm-url "$url"
  --forever --summary-json "$work/controller.json" "${auth[@]}")
publisher_cmd=()
if [ $stream -eq 1 ]; then
  publisher_cmd=($PY "$SRC/examples/python/figure_eight.py" "$scenario" --build "$BUILD"
    --lcm-url "$url" "${auth[@]}")
fi
# The run, driven from Python: its clock (time.monotonic) is the processes' CLOCK_MONOTONIC, the
# clock of plant_status_t.utime_wall.
PYTHONPATH="$BUILD/python:$BUILD/lcm:$PYTHONPATH" $PY - "$work" "$url" "$trace" \
  "${#plant_cmd[@]}" "${plant_cmd[@]}" "${#controller_cmd[@]}" "${controller_cmd[@]}" \
  "${#publisher_cmd[@]}" ${publisher_cmd[@]+"${publisher_cmd[@]}"} <<'PY' || exit 1
import json, os, signal, subprocess, sys, time
import lcm
from augtask_msgs import plant_status_t
w, url, trace = sys.argv[1:4]
rest = sys.argv[4:]
cmds = []
while rest:
    n = int(rest[0]); cmds.append(rest[1:1 + n]); rest = rest[1 + n:]
plant_cmd, controller_cmd, publisher_cmd = cmds
ENGAGED_BEFORE = 1000  # engaged ticks before the window opens (set-up long done)
ENGAGED_AFTER = 1000   # engaged ticks after the resume, before it closes
MIN_WINDOW_S = 2.0

def fail(msg):
    for p in procs.values():
        if p.poll() is None:
            p.kill()
    sys.exit(f"FAIL: {msg}")

lc = lcm.LCM(url)
status = []  # (utime_wall s, engaged, message) of every plant_status_t
refs = []    # receive times of reference_t messages
def on_status(channel, data):
    m = plant_status_t.decode(data)
    status.append((m.utime_wall / 1e6, m.ticks_on_time + m.deadline_misses, m))
lc.subscribe("augtask/plant_status", on_status)
lc.subscribe("augtask/reference", lambda c, d: refs.append(time.monotonic()))

def counters():
    if not status:
        return "no plant_status_t received"
    m = status[-1][2]
    return ", ".join(f"{k} {getattr(m, k)}" for k in (
        "ticks", "ticks_on_time", "deadline_misses", "skipped_cycles", "watchdog_trips", "holding",
        "period_max_ns", "wakeup_max_ns"))

def log(name):
    try:
        return open(f"{w}/{name}.log").read()
    except FileNotFoundError:
        return ""

def wait_for(what, cond, timeout):
    """Handles LCM until cond() holds; fails after `timeout` s or if a process died."""
    deadline = time.monotonic() + timeout
    while not cond():
        for name, p in procs.items():
            if p.poll() is not None:
                fail(f"{name} exited ({p.returncode}) while waiting for {what}: {log(name)[-2000:]}")
        if time.monotonic() > deadline:
            fail(f"{what}: not within {timeout} s; plant: {counters()}")
        lc.handle_timeout(10)

# Launch; each process's trace buckets count from its start, between start_lo and start_hi.
procs, start_lo, start_hi = {}, {}, {}
env = dict(os.environ, LD_PRELOAD=trace)
for name, cmd in (("plant", plant_cmd), ("controller", controller_cmd)):
    start_lo[name] = time.monotonic()
    procs[name] = subprocess.Popen(cmd, env=dict(env, AUGTASK_ALLOC_TRACE=f"{w}/{name}_alloc.csv"),
                                   stdout=open(f"{w}/{name}.log", "w"), stderr=subprocess.STDOUT)
if publisher_cmd:
    procs["publisher"] = subprocess.Popen(publisher_cmd, stdout=open(f"{w}/publisher.log", "w"),
                                          stderr=subprocess.STDOUT)
for name in ("plant", "controller"):
    wait_for(f"the {name}'s first line", lambda: log(name) != "", 30)
    start_hi[name] = time.monotonic()
# Start uncertainty: the window is shrunk by it, and by up to a bucket (100 ms) at each end.
slack = max(start_hi[n] - start_lo[n] for n in start_hi)

# The window opens at a status counting ENGAGED_BEFORE engaged ticks (with the stream flowing).
def opened():
    return any(e >= ENGAGED_BEFORE and (not publisher_cmd or (refs and t > refs[0]))
               for t, e, _ in status)
wait_for(f"{ENGAGED_BEFORE} engaged ticks" + (" with the stream flowing" if publisher_cmd else ""),
         opened, 30)
w_a, engaged_a, _ = next((t, e, m) for t, e, m in status
                         if e >= ENGAGED_BEFORE and (not publisher_cmd or t > refs[0]))
wait_for("the window to pass its start", lambda: time.monotonic() > w_a + slack + 0.15, 30)

# The rare event: the controller stopped until the plant's watchdog holds, then resumed.
controller = procs["controller"]
t_stop = time.monotonic()
controller.send_signal(signal.SIGSTOP)
time.sleep(0.12)
try:
    wait_for("the plant's watchdog to hold", lambda: "watchdog: no valid command" in log("plant"), 10)
finally:
    controller.send_signal(signal.SIGCONT)
wait_for("the plant to resume", lambda: "resuming" in log("plant"), 10)
t_resume = time.monotonic()
engaged_resume = status[-1][1] if status else 0
wait_for(f"{ENGAGED_AFTER} engaged ticks after the resume",
         lambda: any(t > t_resume and e >= engaged_resume + ENGAGED_AFTER for t, e, _ in status), 30)
wait_for("the window's length", lambda: time.monotonic() > max(w_a + slack + MIN_WINDOW_S + 0.25,
                                                              t_resume + slack + 0.15), 30)
w_b = time.monotonic()

# Stop: the publisher, the plant, then the controller (as a plant's end finds it).
if "publisher" in procs:
    procs["publisher"].send_signal(signal.SIGINT)
    procs["publisher"].wait(30)
for name in ("plant", "controller"):
    procs[name].send_signal(signal.SIGINT)
    try:
        rc = procs[name].wait(30)
    except subprocess.TimeoutExpired:
        fail(f"{name} did not stop within 30 s of SIGINT")
    if rc != 0:
        fail(f"{name} exited {rc}: {log(name)[-2000:]}")
    time.sleep(0.2)
json.dump({"window": [w_a, w_b], "start_lo": start_lo, "start_hi": start_hi, "stop": t_stop,
           "resume": t_resume, "engaged_at_open": engaged_a}, open(f"{w}/window.json", "w"))
PY
grep -q "watchdog: no valid command" "$work/plant.log" || fail "the plant's watchdog did not trip"
grep -q "resuming" "$work/plant.log" || fail "the plant did not resume"
grep -q "t = 2 s" "$work/controller.log" || fail "no progress line from the controller"
$PY - "$work" $stream <<'PY'
import csv, json, math, sys
w = sys.argv[1]
p = json.load(open(f"{w}/plant.json"))
win = json.load(open(f"{w}/window.json"))
w_a, w_b = win["window"]
engaged = p["ticks_on_time"] + p["deadline_misses"]
print(f"plant: {p['ticks']} ticks, engaged {engaged} ({p['ticks_on_time']} on time, "
      f"{p['deadline_misses']} missed), watchdog trips {p['watchdog_trips']}; auth {p['auth']}, "
      f"commands with a bad tag {p['rejected_bad_tag']}")
# Functional: the loop ran with the controller in it (the waits above saw 2000 engaged ticks).
assert engaged >= 2000, "the loop did not run: " + ", ".join(f"{k} {p[k]}" for k in (
    "ticks", "ticks_on_time", "deadline_misses", "ticks_holding", "skipped_cycles", "watchdog_trips",
    "longest_miss_run", "period_max_ns", "wakeup_max_ns"))
assert p["watchdog_trips"] >= 1, "the plant's watchdog did not trip"
if sys.argv[2] == "1":
    c = json.load(open(f"{w}/controller.json"))
    print(f"controller: reference_t accepted {c['reference_accepted']}, rejected {c['reference_rejected']}")
    assert c["reference_accepted"] >= 100, "the stream did not reach the controller"
    assert c["reference_rejected_bad_tag"] == 0, "the controller refused the publisher's tags"
bad = []
for name in ("plant", "controller"):
    rows = [{k: int(v) for k, v in r.items()} for r in csv.DictReader(open(f"{w}/{name}_alloc.csv"))]
    # The window in this process's trace time (ms since its start), shrunk by the start's
    # uncertainty, then to whole 100 ms buckets inside it.
    lo = math.ceil((w_a - win["start_lo"][name]) * 10) * 100
    hi = math.floor((w_b - win["start_hi"][name]) * 10) * 100
    stop = [(win["stop"] - win["start_hi"][name]) * 1e3, (win["resume"] - win["start_lo"][name]) * 1e3]
    assert hi - lo >= 2000, f"{name}: the window is only {lo}-{hi} ms"
    assert lo <= stop[0] and stop[1] <= hi, f"{name}: the stop ({stop}) is not inside {lo}-{hi} ms"
    def total(col, a, b):
        return sum(r[col] for r in rows if a <= r["t_ms"] < b)
    steady_main = total("main", lo, hi)
    print(f"{name}: loop thread allocations: 0-{lo} ms (set-up) {total('main', 0, lo)}, "
          f"{lo}-{hi} ms (steady, the stop at {stop[0]:.0f}-{stop[1]:.0f} ms inside) {steady_main}, "
          f"after {total('main', hi, 10**9)}; other threads (the log printer) "
          f"{lo}-{hi} ms {total('other', lo, hi)}")
    assert total("main", 0, lo) > 0, f"{name}: the trace counted nothing (not preloaded?)"
    assert rows[-1]["t_ms"] >= hi, f"{name}: the trace ends at {rows[-1]['t_ms']} ms, before the window's end"
    if steady_main:
        bad.append(f"{name}: {steady_main} allocations on the loop thread at " +
                   ", ".join(f"{r['t_ms']} ms: {r['main']}" for r in rows if lo <= r["t_ms"] < hi and r["main"]))
assert not bad, "; ".join(bad)
PY
