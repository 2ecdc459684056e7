#!/usr/bin/python3
"""Unit tests of bench/summary.py: medians from Google Benchmark JSON (aggregates, single runs,
time units), the targets' verdicts, n/a figures and bad input, on hand-written JSON files."""

import io
import json
import math
import os
import sys
import tempfile
import unittest
from contextlib import redirect_stderr, redirect_stdout

SRC = os.environ.get("AUGTASK_SOURCE_DIR",
                     os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
sys.path.insert(0, os.path.join(SRC, "bench"))
import summary  # noqa: E402


def names_read():
    """Every benchmark name the summary reads (asked through Results.us)."""
    asked = []

    class Recorder(summary.Results):
        def us(self, name):
            asked.append(name)
            return 1.0
    summary.rows(Recorder())
    return sorted(set(asked))


def run(name, ns, **extra):
    return {"name": name, "run_name": name, "run_type": "iteration", "repetitions": 1,
            "real_time": ns, "cpu_time": ns, "time_unit": "ns", **extra}


def aggregate(name, kind, ns, reps=5, **extra):
    return {"name": f"{name}_{kind}", "run_name": name, "run_type": "aggregate",
            "repetitions": reps, "aggregate_name": kind, "real_time": ns, "cpu_time": ns,
            "time_unit": "ns", **extra}


def line(table, what):
    """The table row (value, result) whose label is `what`."""
    for row in table:
        if row[0] == "line" and row[1] == what:
            return row[2], row[5]
    raise KeyError(what)


class SummaryTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.names = names_read()

    def tearDown(self):
        self.dir.cleanup()

    def write(self, name, benchmarks):
        path = os.path.join(self.dir.name, name)
        with open(path, "w") as f:
            json.dump({"context": {}, "benchmarks": benchmarks}, f)
        return path

    def results(self, *paths):
        r = summary.Results()
        for p in paths:
            r.add_file(p)
        return r

    def main(self, *args):
        out, err = io.StringIO(), io.StringIO()
        with redirect_stdout(out), redirect_stderr(err):
            code = summary.main(list(args))
        return code, out.getvalue(), err.getvalue()

    def test_reads_the_benchmarks_of_every_subject(self):
        prefixes = {n.split("/")[0] for n in self.names}
        self.assertEqual(prefixes, {"tick", "kdl_pipeline", "eigen_svd_ldlt", "part",
                                    "kdl_part", "auth", "experiment"})

    def test_median_aggregate_wins_over_the_runs(self):
        runs = [run("tick/puma7/far", ns) for ns in (100.0, 900.0, 2000.0)]
        runs += [aggregate("tick/puma7/far", "mean", 1000.0),
                 aggregate("tick/puma7/far", "median", 900.0)]
        r = self.results(self.write("a.json", runs))
        self.assertAlmostEqual(r.us("tick/puma7/far"), 0.9)
        self.assertEqual(r.repetitions, {1, 5})

    def test_median_of_single_runs_and_time_units(self):
        runs = [run("tick/puma7/far", ns) for ns in (400.0, 100.0, 300.0, 200.0)]
        runs.append(dict(run("tick/puma7/near", 1.5), time_unit="us"))
        runs.append(dict(run("tick/planar2/far", 0.002), time_unit="ms"))
        r = self.results(self.write("a.json", runs))
        self.assertAlmostEqual(r.us("tick/puma7/far"), 0.25)  # even count: mean of the middle
        self.assertAlmostEqual(r.us("tick/puma7/near"), 1.5)
        self.assertAlmostEqual(r.us("tick/planar2/far"), 2.0)
        self.assertTrue(math.isnan(r.us("tick/planar2/near")))

    def test_failed_runs_are_not_figures(self):
        r = self.results(self.write("a.json", [
            dict(run("auth/state/decode_verify", 50.0), error_occurred=True,
                 error_message="a signed message did not verify")]))
        self.assertTrue(math.isnan(r.us("auth/state/decode_verify")))

    def full(self, overrides=None):
        """One JSON with every benchmark at 1 µs, except `overrides` (name -> ns)."""
        overrides = overrides or {}
        return self.write("full.json", [run(n, overrides.get(n, 1000.0)) for n in self.names])

    def test_targets_pass_and_miss_at_their_bounds(self):
        ns = {"tick/puma7/far": 500.0, "tick/puma7/near": 525.0,  # near/far 1.05: met
              "tick/puma7/far_moving": 1000.0, "tick/puma7/near_moving": 1001.0,  # 1.001 µs
              "tick/puma7/trajectory": 990.0,
              "kdl_pipeline/puma7/far": 4000.0,  # 8.0x: met
              "kdl_pipeline/puma7/near": 4199.0,  # 4199/525 < 8: missed
              "tick/planar2/far": 200.0, "tick/planar2/near": 212.0}  # 1.06: missed
        table = summary.rows(self.results(self.full(ns)))
        self.assertEqual(line(table, "far, static q"), (0.5, "PASS"))
        self.assertEqual(line(table, "far, moving q (slow sweep)"), (1.0, "PASS"))
        self.assertEqual(line(table, "near, moving q (slow sweep, damping on)")[1], "MISS")
        self.assertEqual(line(table, "speed-up vs KDL, far, static"), (8.0, "PASS"))
        self.assertEqual(line(table, "speed-up vs KDL, near, static")[1], "MISS")
        self.assertEqual(line(table, "near/far puma7 tick, static"), (1.05, "PASS"))
        self.assertEqual(line(table, "near/far planar2 tick, static")[1], "MISS")
        self.assertAlmostEqual(line(table, "speed-up vs KDL, far, tick moving")[0], 4.0)

    def test_limit_stage_ratios(self):
        ns = {"tick/puma7/far": 1500.0, "tick/puma7/far/limits_off": 1000.0,  # 1.5x: met
              "tick/puma7/near": 1600.0, "tick/puma7/near/limits_off": 1000.0,  # 1.6x: missed
              "tick/puma7/far_moving/limits_binding": 1050.0,  # 1.05: met
              "tick/puma7/near_moving/limits_binding": 1060.0,  # 1.06: missed
              "kdl_pipeline/puma7/far": 9000.0}
        table = summary.rows(self.results(self.full(ns)))
        self.assertEqual(line(table, "on/off, far, static"), (1.5, "PASS"))
        self.assertEqual(line(table, "on/off, near, static")[1], "MISS")
        self.assertEqual(line(table, "binding every tick / not binding, far, moving")[1], "PASS")
        self.assertEqual(line(table, "binding every tick / not binding, near, moving")[1], "MISS")
        self.assertAlmostEqual(line(table, "speed-up vs KDL, far / near, static, limits off")[0],
                               9.0)

    def test_derived_figures(self):
        ns = {"auth/command/encode": 100.0, "auth/command/encode_sign": 1100.0,
              "auth/state/decode": 200.0, "auth/state/decode_verify": 1400.0,
              "tick/puma7/trajectory": 1150.0, "part/sigma_update/puma7/trajectory": 610.0,
              "experiment/sigma_update_round_robin/trajectory": 420.0}
        table = summary.rows(self.results(self.full(ns)))
        self.assertAlmostEqual(line(table, "controller per tick: sign command + verify state")[0],
                               2.2)
        value, verdict = line(table, "  tick replay with it (estimated)")
        self.assertAlmostEqual(value, 0.96)
        self.assertEqual(verdict, "PASS")

    def test_counters_come_from_the_median(self):
        name = "experiment/sigma_update_round_robin/trajectory"
        r = self.results(self.write("a.json", [
            run(name, 400.0, max_rel_error=1.0),
            aggregate(name, "median", 400.0, max_rel_error=7e-7, max_rel_error_cyclic=4e-11)]))
        self.assertEqual(r.counter(name, "max_rel_error"), 7e-7)
        self.assertEqual(r.counter(name, "max_rel_error_cyclic"), 4e-11)
        self.assertTrue(math.isnan(r.counter(name, "absent")))

    def test_missing_figures_are_na_and_fail_only_when_required(self):
        path = self.write("part.json", [run(n, 1000.0) for n in self.names
                                        if not n.startswith("kdl_")])
        code, out, _ = self.main(path)
        self.assertEqual(code, 0)
        self.assertIn("KDL pipeline, far", out)
        self.assertIn("n/a (not run)", out)
        code, _, err = self.main(path, "--require-all")
        self.assertEqual(code, 1)
        self.assertIn("KDL pipeline, far", err)
        code, out, _ = self.main(self.full(), "--require-all")
        self.assertEqual(code, 0)
        self.assertNotIn("n/a", out)

    def test_subjects_from_several_files(self):
        tick = self.write("tick.json", [run(n, 1000.0) for n in self.names
                                        if n.startswith("tick/")])
        rest = self.write("rest.json", [run(n, 1000.0) for n in self.names
                                        if not n.startswith("tick/")])
        self.assertEqual(self.main(tick, rest, "--require-all")[0], 0)
        code, _, err = self.main(tick, tick)
        self.assertEqual(code, 2)
        self.assertIn("is in both", err)

    def test_bad_input_is_one_line_and_exit_2(self):
        bad = os.path.join(self.dir.name, "bad.json")
        with open(bad, "w") as f:
            f.write("{not json")
        for path, words in ((bad, "is not JSON"), (os.path.join(self.dir.name, "none.json"),
                                                   "cannot read"),
                            (self.write("list.json", []), "")):
            code, _, err = self.main(path)
            if words:
                self.assertEqual(code, 2, path)
                self.assertIn(words, err)
        with open(bad, "w") as f:
            json.dump({"context": {}}, f)
        code, _, err = self.main(bad)
        self.assertEqual(code, 2)
        self.assertIn("no 'benchmarks' list", err)


if __name__ == "__main__":
    unittest.main()
