#!/usr/bin/python3
"""The tick_bench summary: figures, the issue's targets and PASS/MISS, from Google Benchmark JSON.

usage: bench/summary.py FILE.json [FILE.json ...] [--require-all]

FILE is what `tick_bench --benchmark_out=FILE --benchmark_out_format=json` writes (several files
when the subjects ran separately, e.g. with --benchmark_filter). Every figure is the median real
time per call of a benchmark: Google Benchmark's own *_median aggregate when it ran with
repetitions, else the median of that benchmark's runs. Ratios are of those medians. A figure
whose benchmark did not run (or failed) is "n/a".

The issue's targets: the puma7 tick's median <= 1.0 µs (static, moving and the replayed run),
>= 8x faster than the KDL pipeline, near/far cost ratio <= 1.05 (puma7 and planar2); the tick
with its joint-limit stage <= 1.5x the tick without it, and binding / not binding <= 1.05. A missed
target is reported (MISS), not an error: the exit code is 0, 1 with --require-all when a figure
is n/a, 2 on unreadable input.
"""

import argparse
import json
import math
import statistics
import sys

NS_PER_UNIT = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
TICK_TARGET_US = 1.0
SPEEDUP_TARGET = 8.0
NEAR_FAR_TARGET = 1.05
LIMITS_TARGET = 1.5


class InputError(Exception):
    """An unreadable or malformed JSON file; reported as one line, exit code 2."""


class Results:
    """Median real time (ns) and counters of every benchmark in one or more JSON files."""

    def __init__(self):
        self.median_ns = {}  # run name -> ns (the *_median aggregate)
        self.single_ns = {}  # run name -> [ns] (iteration runs)
        self.counters = {}  # run name -> {counter: value} (of the median, or the last run)
        self.repetitions = set()
        self._source = {}  # run name -> (file number, path): one benchmark in two files is refused
        self._files = 0

    def add_file(self, path):
        try:
            with open(path) as f:
                doc = json.load(f)
        except OSError as e:
            raise InputError(f"cannot read {path}: {e.strerror}") from e
        except json.JSONDecodeError as e:
            raise InputError(f"{path} is not JSON: {e}") from e
        runs = doc.get("benchmarks") if isinstance(doc, dict) else None
        if not isinstance(runs, list):
            raise InputError(f"{path} has no 'benchmarks' list (is it --benchmark_out JSON?)")
        self._files += 1
        for run in runs:
            self._add_run((self._files, path), run)

    def _add_run(self, source, run):
        path = source[1]
        try:
            name = run.get("run_name", run["name"])
            kind = run.get("run_type", "iteration")
            unit = run.get("time_unit", "ns")
            ns = float(run["real_time"]) * NS_PER_UNIT[unit] if "real_time" in run else None
        except (KeyError, TypeError, ValueError, AttributeError) as e:
            raise InputError(f"{path}: malformed benchmark entry {run!r:.80}") from e
        if self._source.setdefault(name, source) != source:
            raise InputError(f"benchmark {name} is in both {self._source[name][1]} and {path}")
        if run.get("error_occurred") or ns is None:
            return
        if "repetitions" in run:
            self.repetitions.add(int(run["repetitions"]))
        counters = {k: v for k, v in run.items() if k not in KNOWN_KEYS
                    and isinstance(v, (int, float)) and not isinstance(v, bool)}
        if kind == "aggregate":
            if run.get("aggregate_name") == "median":
                self.median_ns[name] = ns
                self.counters[name] = counters
        else:
            self.single_ns.setdefault(name, []).append(ns)
            self.counters.setdefault(name, counters)

    def us(self, name):
        """Median real time per call (µs) of benchmark `name`, or NaN if it did not run."""
        if name in self.median_ns:
            return self.median_ns[name] * 1e-3
        runs = self.single_ns.get(name)
        return statistics.median(runs) * 1e-3 if runs else math.nan

    def counter(self, name, key):
        """Counter `key` of benchmark `name`, or NaN."""
        return float(self.counters.get(name, {}).get(key, math.nan))


KNOWN_KEYS = {"name", "family_index", "per_family_instance_index", "run_name", "run_type",
              "repetitions", "repetition_index", "threads", "iterations", "real_time",
              "cpu_time", "time_unit", "aggregate_name", "aggregate_unit", "error_occurred",
              "error_message", "label"}


def verdict(passed, value):
    if math.isnan(value):
        return "n/a"
    return "PASS" if passed else "MISS"


def div(a, b):
    return a / b if b else math.nan


def rows(r):
    """The summary as a list of ('section', title) and ('line', what, value, unit, target,
    result) and ('note', text), in print order."""
    out = []
    us = r.us
    far, near = us("tick/puma7/far"), us("tick/puma7/near")
    far_mov, near_mov = us("tick/puma7/far_moving"), us("tick/puma7/near_moving")
    traj = us("tick/puma7/trajectory")
    kdl_far, kdl_near = us("kdl_pipeline/puma7/far"), us("kdl_pipeline/puma7/near")
    eig_far, eig_near = us("eigen_svd_ldlt/puma7/far"), us("eigen_svd_ldlt/puma7/near")
    p2_far, p2_near = us("tick/planar2/far"), us("tick/planar2/near")
    p2_far_mov, p2_near_mov = us("tick/planar2/far_moving"), us("tick/planar2/near_moving")

    def section(title):
        out.append(("section", title))

    def line(what, value, unit="us", target="", result=""):
        out.append(("line", what, value, unit, target, result))

    def tick(what, v):
        line(what, v, "us", f"<= {TICK_TARGET_US:.1f} us", verdict(v <= TICK_TARGET_US, v))

    def ratio(what, v, target, at_least):
        line(what, v, "x", f"{'>=' if at_least else '<='} {target:.2f}",
             verdict(v >= target if at_least else v <= target, v))

    section("puma7 tick (AugmentedTaskSolver::Tick)")
    tick("far, static q", far)
    tick("near, static q (damping on)", near)
    tick("far, moving q (slow sweep)", far_mov)
    tick("near, moving q (slow sweep, damping on)", near_mov)
    tick("puma7_artificial run replay (first 1 s)", traj)
    section("baselines, puma7, static q")
    line("KDL pipeline, far", kdl_far)
    line("KDL pipeline, near", kdl_near)
    line("Eigen JacobiSVD + LDLT, far", eig_far)
    line("Eigen JacobiSVD + LDLT, near", eig_near)
    out.append(("note", "(KDL chain vs URDF chain over the replay: pose and J max |diff| "
                        f"{r.counter('kdl_pipeline/puma7/far', 'chain_max_diff'):.1e})"))
    section("ratios")
    ratio("speed-up vs KDL, far, static", div(kdl_far, far), SPEEDUP_TARGET, True)
    ratio("speed-up vs KDL, near, static", div(kdl_near, near), SPEEDUP_TARGET, True)
    ratio("speed-up vs KDL, far, tick moving", div(kdl_far, far_mov), SPEEDUP_TARGET, True)
    ratio("speed-up vs KDL, near, tick moving", div(kdl_near, near_mov), SPEEDUP_TARGET, True)
    line("speed-up vs Eigen SVD+LDLT, far / near, static", div(eig_far, far), "x")
    line("", div(eig_near, near), "x")
    ratio("near/far puma7 tick, static", div(near, far), NEAR_FAR_TARGET, False)
    ratio("near/far puma7 tick, moving", div(near_mov, far_mov), NEAR_FAR_TARGET, False)
    ratio("near/far planar2 tick, static", div(p2_near, p2_far), NEAR_FAR_TARGET, False)
    ratio("near/far planar2 tick, moving", div(p2_near_mov, p2_far_mov), NEAR_FAR_TARGET, False)
    line("near/far KDL pipeline (info)", div(kdl_near, kdl_far), "x")
    line("near/far Eigen SVD+LDLT (info)", div(eig_near, eig_far), "x")
    section("joint limits: the tick with its limit stage / without (limits off)")
    for what, name in (("far, static", "far"), ("near, static", "near"),
                       ("far, moving", "far_moving"), ("near, moving", "near_moving")):
        ratio(f"on/off, {what}", div(us(f"tick/puma7/{name}"),
                                     us(f"tick/puma7/{name}/limits_off")), LIMITS_TARGET, False)
    for what in ("far", "near"):
        binding = f"tick/puma7/{what}_moving/limits_binding"
        ratio(f"binding every tick / not binding, {what}, moving",
              div(us(binding), us(f"tick/puma7/{what}_moving")), NEAR_FAR_TARGET, False)
        out.append(("note", f"  ticks limited: {r.counter(binding, 'limited_fraction'):.0%} "
                            f"binding, {r.counter(f'tick/puma7/{what}_moving', 'limited_fraction'):.0%} not"))
    line("speed-up vs KDL, far / near, static, limits off",
         div(kdl_far, us("tick/puma7/far/limits_off")), "x")
    line("", div(kdl_near, us("tick/puma7/near/limits_off")), "x")
    section("other ticks")
    line("planar2, far / near, static", p2_far)
    line("", p2_near)
    line("planar2, far / near, moving", p2_far_mov)
    line("", p2_near_mov)
    for n in ("2", "7", "14"):
        line(f"random chain, n = {n}, static / moving", us(f"tick/random/n={n}"))
        line("", us(f"tick/random/n={n}/moving"))
    section("parts of the puma7 tick, each alone")
    line("FK + geometric + augmented Jacobian", us("part/fk_jacobian/puma7"))
    line("task values and errors (quaternions)", us("part/task_error/puma7"))
    line("sigma estimator Update, static J", us("part/sigma_update/puma7/static"))
    line("sigma estimator Update, run replay J", us("part/sigma_update/puma7/trajectory"))
    line("WDLS Solve (eq. 12)", us("part/wdls_solve/puma7"))
    line("CalcSchedule, far / near (eqs. 19-20)", us("part/schedule/far"))
    line("", us("part/schedule/near"))
    section("parts of the KDL pipeline, each alone")
    line("ChainFkSolverPos_recursive::JntToCart", us("kdl_part/fk"))
    line("ChainJntToJacSolver::JntToJac", us("kdl_part/jacobian"))
    line("Eigen::JacobiSVD of the 7x7 augmented J", us("kdl_part/svd7x7"))
    line("ChainIkSolverVel_wdls::CartToJnt (6 rows)", us("kdl_part/wdls"))
    section("authentication of the 1 kHz messages (crypto_auth, 7 joints), per message")
    for msg in ("state", "command"):
        line(f"{msg}: encode / encode + sign", us(f"auth/{msg}/encode"))
        line("", us(f"auth/{msg}/encode_sign"))
        line(f"{msg}: decode / decode + verify", us(f"auth/{msg}/decode"))
        line("", us(f"auth/{msg}/decode_verify"))
    line("controller per tick: sign command + verify state",
         us("auth/command/encode_sign") - us("auth/command/encode")
         + us("auth/state/decode_verify") - us("auth/state/decode"))
    section("open experiments (candidate optimisations, not the controller's code)")
    rr = "experiment/sigma_update_round_robin/trajectory"
    sigma_rr, sigma_cyclic = us(rr), us("part/sigma_update/puma7/trajectory")
    line("sigma Update, round-robin order, run replay", sigma_rr)
    line("  the solver's cyclic order (as above)", sigma_cyclic)
    tick("  tick replay with it (estimated)", traj - sigma_cyclic + sigma_rr)
    out.append(("note", "  max |sigma_hat - sigma| / max(sigma, eps) over the replay: round-robin "
                        f"{r.counter(rr, 'max_rel_error'):.1e}, cyclic "
                        f"{r.counter(rr, 'max_rel_error_cyclic'):.1e} (the solver's bound: 1e-8)"))
    out.append(("note", "  the same code in the solver's order vs SigmaEstimator, max |diff| "
                        f"{r.counter(rr, 'row_order_vs_solver'):.1e} (0: only the order differs)"))
    return out


def format_table(table, repetitions):
    reps = "/".join(str(n) for n in sorted(repetitions)) or "1"
    text = [f"augtask tick_bench summary: medians of {reps} repetition(s), real time per call",
            f"  {'what':<48} {'value':>10} {'':<4} {'target':<11} result"]
    for row in table:
        if row[0] == "section":
            text.append(f" {row[1]}")
        elif row[0] == "note":
            text.append(f"   {row[1]}")
        else:
            _, what, value, unit, target, result = row
            if math.isnan(value):
                text.append(f"   {what:<47} {'n/a':>10} {'':<4} {target:<11} n/a (not run)")
            else:
                text.append(f"   {what:<47} {value:10.3f} {unit:<4} {target:<11} {result}".rstrip())
    return "\n".join(text)


def missing(table):
    """The figures that are n/a (their benchmark did not run)."""
    return [row[1] or "(continued)" for row in table if row[0] == "line" and math.isnan(row[2])]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("files", nargs="+", metavar="FILE.json",
                    help="tick_bench --benchmark_out=FILE --benchmark_out_format=json")
    ap.add_argument("--require-all", action="store_true",
                    help="exit 1 when a figure is n/a (a benchmark missing from the JSON)")
    args = ap.parse_args(argv)
    results = Results()
    try:
        for path in args.files:
            results.add_file(path)
    except InputError as e:
        print(f"summary: {e}", file=sys.stderr)
        return 2
    table = rows(results)
    print(format_table(table, results.repetitions))
    lost = missing(table)
    if args.require_all and lost:
        print(f"summary: {len(lost)} figure(s) n/a: " + "; ".join(lost), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
