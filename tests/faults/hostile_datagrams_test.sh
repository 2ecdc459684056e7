#!/usr/bin/env bash
# Hostile datagrams (issue 12, item 1): a stranger on the link sends raw UDP (augtask-attack, not
# liblcm) to the run's group: wrapped and 19-byte LCM fragments on every channel, fragment bombs
# (first fragments of 256 MB messages, a new source port each, 20/s for 10 s), 10^5 junk channel
# names and a line-rate junk flood. The plant, the controller, the logger and a live renderer all
# keep running and end normally; their resident and locked memory stay bounded; the loop keeps
# its deadlines as in fault_command_flood and the watchdog trips no more than the machine stalls.
# Functional (plain asserts, first): the attacks start once the controller has control; every
# process is alive after each attack and ends normally; the attacks fall inside the plant's run;
# resident and locked memory grow within their bounds. Timing (timing.py, judged against the
# stall probe run throughout): the attack window's missed share at most twice the quiet
# window's + 1%, and no watchdog trip beyond the machine's own stalls of the controller's CPU;
# neither under ASan (see below).
source "$(dirname "$0")/lib.sh"
ATTACK=$BUILD/tools/augtask-attack
scenario=$SRC/scenarios/puma7_kinematic.yaml
url=$(url_for "$1")
procs=()  # "name pid" of every process under attack
start_logger "$url"; procs+=("logger $logger")
"$BUILD/render/augtask-render" --scenario "$scenario" --lcm-url "$url" --out "$work/render" \
  --width 64 --height 48 --fps 5 --until 49 --idle-timeout 5 --wait-timeout 20 --quiet \
  > "$work/render.log" 2>&1 &
render=$!; procs+=("render $render")
start_stall_probe
# 50 s: room for a slow start of the renderer (SCHED_IDLE) on a loaded machine before the attacks.
start_plant "$scenario" "$url" 50; procs+=("plant $plant")
plant_t0=$(date +%s.%N)
start_controller "$scenario" "$url"; procs+=("controller $controller")
sleep 1.5  # seconds 0..4 of the run: the quiet window, its last 2.5 s sampled as "before"
wait_for_plant_control granted
wait_for_frames "$work/render" 3 30  # the renderer's steady set comes with its first frames
label=before
for i in $(seq 10); do memory; sleep 0.25; done
alive
attack_t0=$(date +%s.%N)
attack wrapped-fragment
attack short-fragment
attack fragment-bomb --count 200 --rate 20
attack junk-channels --count 100000 --rate 50000
attack flood --duration 2
attack_t1=$(date +%s.%N)
label=after; memory
wait $render || fail "the live renderer exited non-zero: $(tail -3 "$work/render.log")"
finish_run "$scenario"
cat "$work/attack.log"
sanitized=$(sanitized_build)
$PY - "$work" "$(dirname "$0")" "$plant_t0" "$attack_t0" "$attack_t1" "$sanitized" <<'PY'
import csv, json, sys
w = sys.argv[1]
plant_t0, attack_t0, attack_t1 = (float(x) for x in sys.argv[3:6])
sanitized = sys.argv[6] == "1"
p = json.load(open(f"{w}/plant.json"))
sys.path.insert(0, sys.argv[2])
from states import plant_statuses, bracket
st = plant_statuses(f"{w}/plant_status.csv")
def window(a, b):  # statuses a..b (1 Hz, cumulative): on-time share and misses in between
    on = st[b]["ticks_on_time"] - st[a]["ticks_on_time"]; miss = st[b]["deadline_misses"] - st[a]["deadline_misses"]
    return on / max(on + miss, 1), miss
# The window: from the last status before the attacks to the first after them, found by the
# statuses' own times (the logger may lose some under the junk flood). The attacks must fall
# inside the plant's run, after at least two statuses of quiet.
a, b = bracket(st, attack_t0, attack_t1)
assert a is not None and a >= 2 and b is not None, \
    f"statuses {len(st)}, attacks {attack_t0 - plant_t0:.1f}..{attack_t1 - plant_t0:.1f} s " \
    f"after the plant's start: bracketed by statuses {a}..{b}"
quiet_share, quiet_miss = window(1, a)  # from second 1 to the attacks
attack_share, attack_miss = window(a, b)  # the attacks (about 19 s)
print(f"hostile datagrams: attacks between statuses {a}..{b} of {len(st)} "
      f"({attack_t0 - plant_t0:.1f}..{attack_t1 - plant_t0:.1f} s after the plant's start); on time without attack {100*quiet_share:.2f}% ({quiet_miss} misses), "
      f"under attack {100*attack_share:.2f}% ({attack_miss} misses); watchdog trips {p['watchdog_trips']}")
from stalls import stalls_on, describe
from timing import TimingChecks
timing = TimingChecks(f"{w}/stalls.hist")
stalls = timing.stalls
print(describe(stalls))
mem = {}
for line in open(f"{w}/memory.txt"):
    label, name, rss, lck = line.split()
    mem.setdefault(name, {}).setdefault(label, []).append((int(rss), int(lck)))
# Bounds (kB): before the attacks (the largest of 10 samples in the quiet window) each process
# has its steady set. The attacks may grow it by
# at most 64 MB resident and 16 MB locked: LCM keeps at most 16 MB of partial messages plus the
# one being received (each bomb's 256 MB is never touched beyond one page; the plant and the
# controller lock memory only as it is touched, see transport/rt_setup.h), at most 1000 queued
# messages per subscription, and a cache entry per channel name seen (10^5 names, ~10 MB).
# Under ASan (which also makes mlockall a no-op) add its quarantine, which keeps up to 256 MB
# of freed memory resident (quarantine_size_mb's default): measured +164 MB.
rss_bound = (64 + (256 if sanitized else 0)) * 1024
for name, by in sorted(mem.items()):
    rss0 = max(r for r, _ in by["before"]); lck0 = max(k for _, k in by["before"])
    peak_rss = max(r for v in by.values() for r, _ in v)
    peak_lck = max(k for v in by.values() for _, k in v)
    per_mode = ", ".join(f"{m} {max(r for r, _ in v) // 1024} MB" for m, v in by.items() if m != "before")
    print(f"{name}: VmRSS {rss0 // 1024} MB before, peak {peak_rss // 1024} MB ({per_mode}); "
          f"VmLck {lck0 // 1024} MB before, peak {peak_lck // 1024} MB")
    assert peak_rss - rss0 <= rss_bound, f"{name}: resident memory grew by {(peak_rss - rss0) // 1024} MB"
    assert peak_lck - lck0 <= 16 * 1024, f"{name}: locked memory grew by {(peak_lck - lck0) // 1024} MB"
# The loop's deadlines and the watchdog, with fault_command_flood's bounds. Not under ASan:
# there each fragment bomb (ASan's malloc and free of 256 MB in LCM's receive thread) stalls
# the process's loop, in the plant and the controller alike: 3700-4300 deadline misses in 5 s
# of bombs, against none without ASan (docs/validation.md). That build checks
# survival and memory, which is what it is for.
if sanitized:
    print("ASan build: deadline and watchdog bounds not checked (see the comment above)")
else:
    timing.check(p["watchdog_trips"] <= stalls_on(stalls, 1),
                 f"the attacks stalled the loop into the watchdog: {p['watchdog_trips']} trips, "
                 f"{stalls_on(stalls, 1)} machine stalls on cpu1")
    timing.check((1 - attack_share) <= 2 * (1 - quiet_share) + 0.01,
                 f"the attacks cost deadlines: {100 * (1 - attack_share):.2f}% missed under attack "
                 f"({attack_miss}) > 2 x {100 * (1 - quiet_share):.2f}% without ({quiet_miss}) + 1%")
timing.finish()
PY
