#!/bin/bash
# bench_summary_reads_tick_bench: a short run of tick_bench (one repetition, a few ms per
# benchmark: the figures are not measurements) written as JSON, then bench/summary.py
# --require-all on it: every figure and target the summary reports has its benchmark in the
# JSON (a renamed or lost benchmark fails), and the run's counters are there.
# usage: tick_bench_summary_test.sh PATH/TO/tick_bench
set -euo pipefail
bench=$1
SRC=${AUGTASK_SOURCE_DIR:?}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$bench" --benchmark_repetitions=1 --benchmark_min_time=0.002 --benchmark_min_warmup_time=0 \
  --benchmark_out="$work/tick.json" --benchmark_out_format=json > "$work/console.txt" \
  || fail "tick_bench failed: $(tail -5 "$work/console.txt")"
/usr/bin/python3 "$SRC/bench/summary.py" "$work/tick.json" --require-all > "$work/summary.txt" \
  || fail "summary.py --require-all failed"
cat "$work/summary.txt"
grep -q "^ puma7 tick (AugmentedTaskSolver::Tick)" "$work/summary.txt" || fail "no tick section"
grep -Eq "far, static q +[0-9.]+ us +<= 1.0 us +(PASS|MISS)" "$work/summary.txt" \
  || fail "no verdict on the static far tick"
# The set-up checks ride on the benchmarks as counters: printed as numbers, not nan.
grep -Eq "KDL chain vs URDF chain .* max \|diff\| [0-9.]+e-[0-9]+\)" "$work/summary.txt" \
  || fail "no KDL chain check"
grep -Eq "round-robin [0-9.]+e-[0-9]+, cyclic [0-9.]+e-[0-9]+" "$work/summary.txt" \
  || fail "no round-robin accuracy"
# The experiment's estimator in the solver's order is the solver's estimator, bit for bit.
grep -Eq "in the solver's order vs SigmaEstimator, max \|diff\| 0\.0e\+00" "$work/summary.txt" \
  || fail "the experiment's estimator in row order is not the solver's"
# The binding case binds every tick, the scenario's limits (100 rad/s) never.
grep -Eq "ticks limited: 100% binding, 0% not" "$work/summary.txt" \
  || fail "the limits-binding case does not bind every tick (or the other one binds)"
# With one benchmark filtered out, --require-all fails and names it.
"$bench" --benchmark_filter='-^kdl_part/fk$' --benchmark_repetitions=1 \
  --benchmark_min_time=0.002 --benchmark_min_warmup_time=0 \
  --benchmark_out="$work/part.json" --benchmark_out_format=json > /dev/null
if /usr/bin/python3 "$SRC/bench/summary.py" "$work/part.json" --require-all > /dev/null \
  2> "$work/err.txt"; then
  fail "summary.py --require-all passed with kdl_part/fk missing"
fi
grep -q "JntToCart" "$work/err.txt" || fail "the missing figure is not named: $(cat "$work/err.txt")"
echo "bench_summary_reads_tick_bench: ok"
