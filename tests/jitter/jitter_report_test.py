#!/usr/bin/python3
"""Unit tests of scripts/jitter_report.py's histogram code: percentiles exact to the bin against
a sorted reference on seeded random data, counts, merging, and the readers."""

import json
import math
import os
import random
import subprocess
import sys
import tempfile
import unittest
from fractions import Fraction

SRC = os.environ.get("AUGTASK_SOURCE_DIR",
                     os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
sys.path.insert(0, os.path.join(SRC, "scripts"))
import jitter_report as jr  # noqa: E402

QUANTILES = (0, 0.001, 0.07, 0.1, 0.25, 0.5, 0.9, 0.99, 0.999, 0.9999, 1)


def to_hist(samples_us):
    """1 µs bins, lower edge; the last bin holds everything >= 100 ms (as the C++ does)."""
    h = {}
    for x in samples_us:
        b = min(int(math.floor(x)), jr.LAST_BIN)
        h[b] = h.get(b, 0) + 1
    return h


def reference(samples_us, p):
    """The p-quantile from the sorted samples: the ⌈p·n⌉-th smallest (exact rank, at least 1),
    reported as the upper edge of its bin, capped at the maximum (the maximum in the last bin)."""
    xs = sorted(samples_us)
    k = max(1, math.ceil(Fraction(str(p)) * len(xs)))
    v = xs[k - 1]
    if math.floor(v) >= jr.LAST_BIN:
        return v, xs[-1]
    return v, min(math.floor(v) + 1.0, xs[-1])


def latencies(rng, n):
    """Wake-up-like latencies (µs): a log-normal body near 40 µs, a tail of stalls up to 150 ms."""
    out = []
    for _ in range(n):
        r = rng.random()
        if r < 0.98:
            out.append(rng.lognormvariate(math.log(40), 0.5))
        elif r < 0.998:
            out.append(rng.uniform(500, 5000))
        else:
            out.append(rng.uniform(90000, 150000))
    return out


class PercentileTest(unittest.TestCase):
    def check(self, samples):
        h = to_hist(samples)
        mx = max(samples)
        for p in QUANTILES:
            v, expected = reference(samples, p)
            got = jr.percentile(h, p, mx)
            self.assertEqual(got, expected, f"p={p}, n={len(samples)}")
            if math.floor(v) < jr.LAST_BIN:
                # Exact to the bin: the sample itself is in [got - 1, got).
                self.assertLessEqual(v, got)
                self.assertLess(got - v, 1.0 + 1e-9)

    def test_matches_sorted_reference_on_seeded_random_latencies(self):
        rng = random.Random(20240607)
        for n in (1, 2, 3, 10, 999, 1000, 1001, 30000):
            with self.subTest(n=n):
                self.check(latencies(rng, n))

    def test_matches_sorted_reference_on_whole_microseconds(self):
        # cyclictest's samples are whole µs: every sample sits on a bin's lower edge.
        rng = random.Random(7)
        for n in (5, 100, 5000):
            with self.subTest(n=n):
                self.check([float(rng.randint(0, 3000)) for _ in range(n)])

    def test_many_ties(self):
        rng = random.Random(11)
        self.check([float(rng.choice((3, 3, 3, 4, 9))) + 0.5 for _ in range(1000)])

    def test_without_maximum_reports_the_upper_edge(self):
        h = {10: 5, 20: 5}
        self.assertEqual(jr.percentile(h, 0.5), 11.0)
        self.assertEqual(jr.percentile(h, 0.51), 21.0)
        self.assertEqual(jr.percentile(h, 1), 21.0)
        self.assertEqual(jr.percentile({jr.LAST_BIN: 1}, 0.5), float(jr.LAST_BIN))

    def test_maximum_caps_the_edge(self):
        self.assertEqual(jr.percentile({40: 3}, 0.5, 40.3), 40.3)
        self.assertEqual(jr.percentile({40: 3}, 0.5, 40.99), 40.99)

    def test_empty_is_none(self):
        self.assertIsNone(jr.percentile({}, 0.5))
        s = jr.stats({})
        self.assertEqual(s["samples"], 0)
        self.assertIsNone(s["p99_us"])
        self.assertIsNone(s["ge_1ms_rate"])

    def test_rank_is_exact_where_double_precision_is_one_off(self):
        # 0.07 * 100 = 7.000000000000001 in double: ceil gives 8; the exact rank is 7.
        self.assertEqual(jr.quantile_rank(0.07, 100), 7)
        self.assertEqual(jr.quantile_rank(0.07, 100, exact=False), 8)
        h = {b: 1 for b in range(100)}
        self.assertEqual(jr.percentile(h, 0.07), 7.0)
        self.assertEqual(jr.percentile(h, 0.07, exact=False), 8.0)
        self.assertEqual(jr.quantile_rank(0, 10), 1)
        self.assertEqual(jr.quantile_rank(1, 10), 10)
        with self.assertRaises(ValueError):
            jr.quantile_rank(1.5, 10)


class CountTest(unittest.TestCase):
    def test_counts_and_merge_against_reference(self):
        rng = random.Random(99)
        a, b = latencies(rng, 5000), latencies(rng, 3000)
        ha, hb = to_hist(a), to_hist(b)
        merged = jr.merge_hists([ha, hb])
        self.assertEqual(merged, to_hist(a + b))
        self.assertEqual(jr.hist_total(merged), 8000)
        for t in (0, 1, 40, 500, 1000, 99999):
            self.assertEqual(jr.count_at_least(merged, t),
                             sum(1 for x in a + b if min(math.floor(x), jr.LAST_BIN) >= t))
        s = jr.stats(merged, max(a + b))
        self.assertEqual(s["samples"], 8000)
        self.assertEqual(s["ge_1ms"], sum(1 for x in a + b if x >= 1000))
        self.assertAlmostEqual(s["ge_1ms_rate"], s["ge_1ms"] / 8000)
        self.assertEqual(s["ge_half_period"], sum(1 for x in a + b if x >= 500))
        self.assertEqual(s["max_us"], max(a + b))
        self.assertEqual(s["p50_us"], reference(a + b, 0.5)[1])

    def test_period_lateness_is_two_periods(self):
        s = jr.stats({999: 10, 1000: 10, 1999: 1, 2000: 2}, period=True)
        self.assertEqual(s["ge_2ms"], 2)
        self.assertEqual(s["ge_1ms"], 13)


class ReaderTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.addCleanup(self.dir.cleanup)

    def write(self, name, text):
        path = os.path.join(self.dir.name, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def test_hist_csv(self):
        path = self.write("h.csv", "name,bin_us,count\nwakeup,3,2\nwakeup,99999,1\nrtt,120,5\n")
        h = jr.read_hist_csv(path)
        self.assertEqual(h, {"wakeup": {3: 2, 99999: 1}, "rtt": {120: 5}})

    def test_hist_csv_rejects_bad_rows(self):
        for text in ("bin,count\n", "name,bin_us,count\nwakeup,x,1\n",
                     "name,bin_us,count\nwakeup,-1,1\n", "name,bin_us,count\nwakeup,100000,1\n"):
            with self.subTest(text=text):
                with self.assertRaises(jr.InputError):
                    jr.read_hist_csv(self.write("bad.csv", text))
        with self.assertRaises(jr.InputError):
            jr.read_hist_csv(os.path.join(self.dir.name, "missing.csv"))

    def test_cyclictest_overflows_go_to_the_last_bin(self):
        js = {"num_threads": 2, "thread": {
            "0": {"histogram": {"20": 3, "1500": 1}, "cycles": 6, "min": 20, "max": 123456,
                  "avg": 1.0, "cpu": 0},
            "1": {"histogram": {"30": 2}, "cycles": 2, "min": 30, "max": 30, "avg": 30.0,
                  "cpu": 1}}}
        self.write("cyclictest.json", json.dumps(js))
        rows = ["# Histogram"] + [f"{b:06d} {3 if b == 20 else (1 if b == 1500 else 0):06d}\t"
                                  f"{2 if b == 30 else 0:06d}" for b in range(2000)]
        rows += ["# Total: 000000004 000000002", "# Histogram Overflows: 00002 00000"]
        self.write("cyclictest.hist", "\n".join(rows) + "\n")
        _, threads = jr.read_cyclictest(self.dir.name)
        t0, t1 = threads
        self.assertEqual(t0["cpu"], 0)
        self.assertTrue(t0["histfile_matches_json"])
        self.assertEqual(t0["overflows"], 2)
        self.assertEqual(t0["hist"], {20: 3, 1500: 1, jr.LAST_BIN: 2})
        self.assertEqual(jr.hist_total(t0["hist"]), t0["cycles"])
        self.assertEqual(jr.percentile(t0["hist"], 1, t0["max_us"]), 123456.0)
        self.assertEqual(t1["hist"], {30: 2})

    def test_summaries_lacking_keys_are_input_errors(self):
        with self.assertRaises(jr.InputError) as e:
            jr.need_keys({"ticks": 1}, jr.REQUIRED_PLANT, "slice1/loop/plant.json")
        self.assertIn("slice1/loop/plant.json lacks ticks_on_time", str(e.exception))
        self.assertIn("longest_miss_run", str(e.exception))
        jr.need_keys({"ticks": 1}, ("ticks",), "x")  # nothing missing: no error


class PingPongTest(unittest.TestCase):
    """The loop against the ping-pong (the structure's own limit): the ratio, and no division
    by zero when the ping-pong missed nothing."""

    @staticmethod
    def case(misses, engaged, rtt):
        return {"miss_rate": misses / engaged, "miss_rate_95ci": jr.wilson(misses, engaged),
                "round_trip": jr.stats(rtt), "plant_step": jr.stats({60: 10}),
                "controller_compute": jr.stats({3: 10})}

    def test_ratio_and_round_trip_added(self):
        lp = jr.loop_over_pingpong(self.case(30, 10000, {90: 99, 400: 1}),
                                   self.case(20, 10000, {50: 99, 300: 1}))
        self.assertAlmostEqual(lp["ratio"], 1.5)
        self.assertNotIn("pingpong_missed_nothing", lp)
        self.assertEqual(lp["round_trip_added_us"]["p50_us"], 40)
        self.assertEqual(lp["round_trip_added_us"]["max_us"], 100)
        self.assertEqual(lp["plant_step"]["p50_us"], 61)

    def test_pingpong_missing_nothing_gives_a_bound_not_a_ratio(self):
        lp = jr.loop_over_pingpong(self.case(30, 10000, {90: 10}), self.case(0, 10000, {50: 10}))
        self.assertIsNone(lp["ratio"])
        self.assertTrue(lp["pingpong_missed_nothing"])
        hi = jr.wilson(0, 10000)[1]
        self.assertAlmostEqual(lp["ratio_lower_bound"], 0.003 / hi)
        text = "\n".join(jr.pingpong_gap(lp))
        self.assertIn("the ping-pong missed nothing", text)
        self.assertIn("no ratio", text)

    def test_noise_threshold_is_the_tests_one(self):
        sys.path.insert(0, os.path.join(SRC, "tests", "processes"))
        import timing
        self.assertEqual(jr.noise_threshold(), timing.NOISE_THRESHOLD)


class PackageTest(unittest.TestCase):
    def test_the_command_line_runs_from_each_entry(self):
        scripts = os.path.join(SRC, "scripts")
        for cmd in ([sys.executable, os.path.join(scripts, "jitter_report.py")],
                    [sys.executable, os.path.join(scripts, "jitter_report")],
                    [sys.executable, "-m", "jitter_report"]):
            with self.subTest(cmd=cmd):
                r = subprocess.run(cmd + ["/nonexistent-jitter-dir"], cwd=scripts,
                                   capture_output=True, text=True)
                self.assertEqual(r.returncode, 2)
                self.assertEqual(r.stderr, "jitter_report: no folder /nonexistent-jitter-dir\n")


if __name__ == "__main__":
    unittest.main(verbosity=1)
