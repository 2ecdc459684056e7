#!/usr/bin/env bash
# Every plot script, given a CSV that lacks a column it needs (or no/empty file), exits 2 with
# "plot_X.py: FILE lacks column(s) ... (needs ...)" (or a clear read error) and no traceback.
set -euo pipefail
SRC=${AUGTASK_SOURCE_DIR:?}
PY=/usr/bin/python3
work=$(mktemp -d /tmp/augtask-plot-test.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# expect SCRIPT WANT_TEXT... -- ARGS...: exit code 2, stderr has every WANT_TEXT, no traceback,
# no PNG written.
expect() {
  local script=$1; shift
  local want=()
  while [ "$1" != "--" ]; do want+=("$1"); shift; done; shift
  local rc=0 err
  rm -f "$work/out.png"
  err=$("$PY" "$SRC/scripts/$script" "$@" --out "$work/out.png" 2>&1 >/dev/null) || rc=$?
  [ "$rc" = 2 ] || fail "$script $*: exit code $rc, want 2 ($err)"
  grep -q Traceback <<< "$err" && fail "$script: traceback: $err"
  for w in "$script:" "${want[@]}"; do
    grep -qF -- "$w" <<< "$err" || fail "$script: message lacks '$w': $err"
  done
  [ ! -e "$work/out.png" ] || fail "$script wrote a PNG on bad input"
  echo "ok: $err"
}

# A planar-looking CSV without sigma_hat / lambda / w ... and a puma-looking one without q5, q7.
{ echo t,q1,q2,xd_x,x_x,e_x,xd_y,x_y,e_y,e_pos,e_rot,e_c,sigma,status
  echo 0,0,1,1,1,0,1,1,0,0,0,0,0.6,0
  echo 0.001,0,1,1,1,0,1,1,0,0,0,0,0.6,0; } > "$work/no_sigma_hat.csv"
printf 't,q1,q2,q3,q4,sigma_hat\n0,0,0,0,0,0.1\n' > "$work/no_q5.csv"
printf 't,q1\n0,0\n' > "$work/no_q3.csv"
c=$work/no_sigma_hat.csv
e=(--epsilon 0.01)
expect plot_fig2.py "$c lacks column(s) sigma_hat (needs" -- --csv "$c" "${e[@]}"
expect plot_fig3.py "$c lacks column(s) sigma_hat, lambda (needs" -- --csv "$c" "${e[@]}"
expect plot_fig5.py "$work/no_q5.csv lacks column(s) q5, q7 (needs" -- --csv "$work/no_q5.csv"
expect plot_fig6.py "$c lacks column(s) sigma_hat, lambda (needs" -- --csv "$c" "${e[@]}"
expect plot_fig7.py "$work/no_q3.csv lacks column(s) q3 (needs" -- --csv "$work/no_q3.csv"
expect plot_fig8.py "$c lacks column(s) sigma_hat, lambda (needs" -- --csv "$c" "${e[@]}"
expect plot_errors.py "$c lacks column(s) w, sigma_hat (needs" -- --csv "$c"
expect plot_sigma_lambda_w.py "$c lacks column(s) sigma_hat, lambda, w (needs" -- --csv "$c"
expect plot_joints.py "needs --scenario YAML" -- --csv "$c"
expect plot_joints.py "$work/no_q3.csv lacks column(s) q2, q3, q4, q5, q6, q7 (needs" -- --csv "$work/no_q3.csv" \
  --scenario "$SRC/scenarios/puma7_artificial.yaml"
expect plot_task_path.py "--rows x,w: give two of the run's task rows (x, y)" -- --csv "$c" --rows x,w
expect plot_task_path.py "$work/no_q3.csv has 0 task row(s): a plane needs two" -- \
  --csv "$work/no_q3.csv"

# Missing, empty and non-numeric files; missing epsilon.
figs=(plot_fig2.py plot_fig3.py plot_fig5.py plot_fig6.py plot_fig7.py plot_fig8.py plot_errors.py
      plot_sigma_lambda_w.py)
for s in "${figs[@]}"; do
  expect "$s" "cannot read $work/missing.csv" "No such file" -- --csv "$work/missing.csv" "${e[@]}"
done
: > "$work/empty.csv"
expect plot_fig3.py "$work/empty.csv is empty" -- --csv "$work/empty.csv" "${e[@]}"
printf 't,sigma_hat,lambda\n0,oops,0\n' > "$work/nan.csv"
expect plot_fig3.py "line 2 column sigma_hat: 'oops' is not a number" -- \
  --csv "$work/nan.csv" "${e[@]}"
printf 't,sigma_hat,lambda\n0,0.5,0\n0.001,0.4,0\n' > "$work/ok.csv"
expect plot_fig3.py "needs epsilon" -- --csv "$work/ok.csv"
expect plot_fig3.py "cannot read scenario $work/none.yaml" -- \
  --csv "$work/ok.csv" --scenario "$work/none.yaml"

# plot_all: no run CSV in the run directory.
rc=0
err=$("$PY" "$SRC/scripts/plot_all.py" --run-dir "$work" \
  --scenario "$SRC/scenarios/planar2_line.yaml" --name x 2>&1 >/dev/null) || rc=$?
[ "$rc" = 2 ] && grep -qF "plot_all.py: no run CSV $work/run.csv" <<< "$err" ||
  fail "plot_all: rc $rc: $err"
echo "ok: $err"

# --help works for every script.
for s in "${figs[@]}" plot_joints.py plot_task_path.py plot_all.py; do
  "$PY" "$SRC/scripts/$s" --help | grep -q -- "--csv\|--run-dir" || fail "$s --help"
done
echo "PASS"
