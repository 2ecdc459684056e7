#!/usr/bin/env bash
# plot_all on an augtask-offline run of planar2_line writes fig2_path.png, fig3_sigma_lambda.png
# and the standard figures errors.png, joints.png, sigma_lambda_w.png and task_path.png into
# RUN_DIR/figures/ (valid PNGs > 10 kB, 640 px wide) and prints their paths; a scenario without
# claims gets the standard figures alone; an unknown claims value is refused (exit 2).
set -euo pipefail
SRC=${AUGTASK_SOURCE_DIR:?}
BUILD=${AUGTASK_BUILD:?}
PY=/usr/bin/python3
work=$(mktemp -d /tmp/augtask-plot-test.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

offline=$BUILD/controller/augtask-offline
[ -x "$offline" ] || fail "$offline missing: build it (ninja -C $BUILD augtask-offline)"
scenario=$SRC/scenarios/planar2_line.yaml
run=$work/planar2_line
mkdir -p "$run"
"$offline" --scenario "$scenario" --csv "$run/run.csv" --quiet

out=$("$PY" "$SRC/scripts/plot_all.py" --run-dir "$run" --scenario "$scenario" --name planar2_line)
want="$run/figures/fig2_path.png
$run/figures/fig3_sigma_lambda.png
$run/figures/errors.png
$run/figures/joints.png
$run/figures/sigma_lambda_w.png
$run/figures/task_path.png"
[ "$out" = "$want" ] || fail "plot_all printed:
$out
want:
$want"
check_png() {
  local f=$1 size
  [ -f "$f" ] || fail "no $f"
  size=$(stat -c %s "$f")
  [ "$size" -gt 10000 ] || fail "$f is only $size bytes"
  [ "$(head -c 8 "$f" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "$f is not a PNG"
  echo "ok: $f ($size bytes)"
}
while read -r f; do check_png "$f"; done <<< "$out"
n=$(find "$run/figures" -type f | wc -l)
[ "$n" = 6 ] || fail "figures/ has $n files, want 6"

# Image size: 6.4 x 4.8 in at 100 dpi (errors.png is taller: 6.4 x 7.2 in).
"$PY" - "$run/figures" <<'PY'
import struct, sys, os
d = sys.argv[1]
for name, want in (("fig2_path.png", (640, 480)), ("fig3_sigma_lambda.png", (640, 480)),
                   ("errors.png", (640, 720)), ("joints.png", (640, 640)),
                   ("sigma_lambda_w.png", (640, 480)), ("task_path.png", (640, 480))):
    with open(os.path.join(d, name), "rb") as f:
        head = f.read(24)
    wh = struct.unpack(">II", head[16:24])
    if wh != want:
        sys.exit("FAIL: %s is %dx%d px, want %dx%d" % ((name,) + wh + want))
    print("ok: %s %dx%d px" % ((name,) + wh))
PY

# A scenario without paper claims (a user's own task): the standard figures only. (An unknown
# claims value does not get this far: the one loader rejects it, exit 2.)
sed '/^claims:.*/d' "$scenario" | sed "s#\.\./models/#$SRC/models/#" > "$work/other.yaml"
rm -rf "$run/figures"
"$PY" "$SRC/scripts/plot_all.py" --run-dir "$run" --scenario "$work/other.yaml" --name other > /dev/null
[ "$(ls "$run/figures" | tr '\n' ' ')" = "errors.png joints.png sigma_lambda_w.png task_path.png " ] ||
  fail "no claims made: $(ls "$run/figures")"
sed 's/^claims:.*/claims: something_else/' "$scenario" | sed "s#\.\./models/#$SRC/models/#" > "$work/bad.yaml"
rc=0; err=$("$PY" "$SRC/scripts/plot_all.py" --run-dir "$run" --scenario "$work/bad.yaml" \
  --name other 2>&1 >/dev/null) || rc=$?
[ "$rc" = 2 ] || fail "unknown claims: exit $rc, want 2"
grep -qF "claims" <<< "$err" || fail "unknown claims: message does not name the key: $err"
echo "PASS"
