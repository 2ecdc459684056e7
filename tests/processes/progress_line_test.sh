#!/usr/bin/env bash
# The controller's once-per-second progress line (issue 13, item 4) says how the last second
# went: min sigma-hat, share of damped ticks (lambda > 0), max position, orientation and
# constraint errors. A lockstep run of puma7_artificial (whose reference passes the singular
# pose at whole seconds, where the old line printed sigma-hat 0.0000 every time); every line is
# compared with the run CSV's rows of the same second.
# All checks are functional: lockstep has no deadlines (no timing checks, no stall probe).
source "$(dirname "$0")/lib.sh"
scenario=$SRC/scenarios/puma7_artificial.yaml
url=$(url_for "$1")
"$BUILD/plant/augtask-plant" --scenario "$scenario" --lcm-url "$url" --mode lockstep --duration 4 \
  --quiet > "$work/plant.log" 2>&1 &
plant=$!
"$BUILD/controller/augtask-controller" --scenario "$scenario" --lcm-url "$url" --duration 4 \
  --csv "$work/run.csv" > "$work/controller.log" 2>&1 || fail "controller: $(cat "$work/controller.log")"
wait $plant || fail "plant exited non-zero: $(cat "$work/plant.log")"
$PY - "$work" <<'PY'
import csv, re, sys
w = sys.argv[1]
pat = re.compile(r"t = (\d+) s, last second \((\d+) ticks\): min sigma-hat (\S+), damped (\S+)%, "
                 r"max \|e_pos\| (\S+) m, max \|e_rot\| (\S+) rad, max \|e_c\| (\S+), "
                 r"limited (\d+) \(joint -?\d+, min alpha \S+\), failed (\d+)$")
lines = [pat.search(l) for l in open(f"{w}/controller.log")]
lines = [m for m in lines if m]
rows = list(csv.DictReader(open(f"{w}/run.csv")))
assert len(lines) == 3, f"expected 3 progress lines in a 4 s run, got {len(lines)}"
def close(a, b, rel):  # printed with %.3g / %.4g
    return abs(a - b) <= rel * max(abs(b), 1e-300)
for m in lines:
    s, ticks = int(m[1]), int(m[2])
    got = [float(x) for x in m.groups()[2:7]]
    sec = [r for r in rows if s - 1 <= float(r["t"]) + 1e-9 < s]
    limited, failed = int(m[8]), int(m[9])
    want_limited = sum(int(r["status"]) == 2 for r in sec) 
    assert limited == want_limited, f"second {s}: limited {limited} in the line, {want_limited} in the CSV"
    assert failed == 0, f"second {s}: {failed} failed ticks"
    want = [min(float(r["sigma_hat"]) for r in sec),
            100.0 * sum(float(r["lambda"]) > 0 for r in sec) / len(sec),
            max(float(r["e_pos"]) for r in sec), max(float(r["e_rot"]) for r in sec),
            max(float(r["e_c"]) for r in sec)]
    print(f"t = {s} s: line {got}, CSV {['%.4g' % v for v in want]}, {ticks} ticks")
    assert ticks == len(sec) == 1000, f"second {s}: {ticks} ticks in the line, {len(sec)} in the CSV"
    assert close(got[0], want[0], 6e-4), f"second {s}: min sigma-hat {got[0]} vs {want[0]}"
    assert abs(got[1] - want[1]) <= 0.051, f"second {s}: damped {got[1]}% vs {want[1]}%"
    for i, name in ((2, "e_pos"), (3, "e_rot"), (4, "e_c")):
        assert close(got[i], want[i], 6e-3), f"second {s}: max {name} {got[i]} vs {want[i]}"
# The line says something a single sample could not: the run is damped part of each second and
# its errors vary, whereas sigma-hat at whole seconds is the singular pose's.
assert any(0 < float(m[4]) < 100 for m in lines), "no second is partly damped"
PY
