#!/usr/bin/env bash
# Your own robot (examples/own_robot): a published-style URDF (package:// meshes that are not
# here, no <mujoco> block) through the real plant and controller in lockstep, rendered offline:
# the plant and the renderer take the URDF as it is (the tool frame survives, missing meshes
# are drawn as capsules with a warning), the lockstep run reproduces the in-process one, and the
# tool tracks its circle to 1e-4 m / 1e-4 rad (measured: 1.5e-6 m, 6.4e-7 rad).
# All checks are functional: lockstep has no deadlines (no timing checks, no stall probe).
# usage: own_robot_test.sh PORT
source "$(dirname "$0")/lib.sh"
scenario=$SRC/examples/own_robot/arm7_circle.yaml
"$SRC/scripts/run" "$scenario" --mode lockstep --lcm-url "$(url_for "$1")" --out "$work/run" --no-render --quiet
grep -q "drawn as capsules" "$work/run/plant.log" || { echo "FAIL: no missing-mesh warning in plant.log"; exit 1; }
"$BUILD/controller/augtask-offline" --scenario "$scenario" --csv "$work/ideal.csv" --quiet
"$BUILD/render/augtask-render" --scenario "$scenario" --log "$work/run/log.lcm" --out "$work/render" \
  --fps 4 --msaa 0 --quiet 2> "$work/render.err"
grep -q "drawn as capsules" "$work/render.err" || { echo "FAIL: render did not warn of the missing meshes"; exit 1; }
# --package-path: the collision meshes found there (binary STL), only the .dae visuals missing.
mkdir -p "$work/pkgs/fake_arm_description/meshes/collision"
$PY - "$work/pkgs/fake_arm_description/meshes/collision" <<'PY'
import struct, sys
tri = [((0, 0, 0), (0.05, 0, 0), (0, 0.05, 0)), ((0, 0, 0), (0, 0.05, 0), (0, 0, 0.05)),
       ((0, 0, 0), (0, 0, 0.05), (0.05, 0, 0)), ((0.05, 0, 0), (0, 0, 0.05), (0, 0.05, 0))]
for name in ["base_link"] + [f"link{i}" for i in range(1, 8)]:
    with open(f"{sys.argv[1]}/{name}.stl", "wb") as f:
        f.write(b"\0" * 80 + struct.pack("<I", len(tri)))
        for t in tri:
            f.write(struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *v) for v in t) + b"\0\0")
PY
"$BUILD/render/augtask-render" --scenario "$scenario" --log "$work/run/log.lcm" --out "$work/render_pkg" \
  --fps 1 --msaa 0 --quiet --package-path "$work/pkgs" 2> "$work/render_pkg.err"
grep -q ": 8 mesh(es) missing or unreadable" "$work/render_pkg.err" ||
  { echo "FAIL: --package-path: $(cat "$work/render_pkg.err")"; exit 1; }
frames=$(ls "$work/render/frames" | wc -l)
[ "$frames" -eq 17 ] || { echo "FAIL: $frames frames, expected 17 (4 s at 4 fps)"; exit 1; }
$PY - "$work/ideal.csv" "$work/run/run.csv" <<'PY'
import csv, sys
a = list(csv.DictReader(open(sys.argv[1]))); b = list(csv.DictReader(open(sys.argv[2])))
assert len(a) == len(b) == 4000, f"rows: ideal {len(a)}, processes {len(b)}"
worst = max(abs(float(ra[k]) - float(rb[k])) for ra, rb in zip(a, b) for k in ra)
e_pos = max(float(r["e_pos"]) for r in b); e_rot = max(float(r["e_rot"]) for r in b)
e_c = max(abs(float(r["e_c"])) for r in b)
print(f"own robot: lockstep vs ideal {worst:.3g}; tool error max {e_pos:.3g} m, {e_rot:.3g} rad; q3 {e_c:.3g} rad")
assert worst <= 1e-9, f"lockstep differs from the in-process run by {worst}"
assert e_pos <= 1e-4 and e_rot <= 1e-4 and e_c <= 1e-4, "tracking beyond 1e-4"
PY
