"""1 µs latency histograms: dict bin_us (int, lower edge) -> count (int). Bin b holds [b, b+1)
µs; the last bin, LAST_BIN, holds everything >= 100 ms. Percentiles are exact to the bin (the
convention of augtask::LatencyHistogram::PercentileNs)."""

import math
from fractions import Fraction

LAST_BIN = 99999  # µs; holds every sample >= 100 ms (as in transport/timing_stats.h)
PERIOD_US = 1000  # the loop's and cyclictest's period


def hist_total(hist):
    """Number of samples in a histogram."""
    return sum(hist.values())


def merge_hists(hists):
    """Sum of several histograms (a new dict)."""
    out = {}
    for h in hists:
        for b, c in h.items():
            out[b] = out.get(b, 0) + c
    return out


def quantile_rank(p, n, exact=True):
    """1-based rank of the p-quantile of n samples: ⌈p·n⌉, at least 1. exact=False computes it
    in double precision like the C++ LatencyHistogram (which can be one off, e.g. 0.07·100)."""
    if not 0 <= p <= 1:
        raise ValueError(f"quantile {p} is not in [0, 1]")
    if exact:
        need = math.ceil(Fraction(str(p)) * n)
    else:
        need = math.ceil(p * n)
    return max(1, need)


def percentile(hist, p, max_value=None, exact=True):
    """The p-quantile (µs) of a histogram, exact to the bin: the upper edge of the bin that holds
    the ⌈p·n⌉-th smallest sample, capped at max_value (the exact maximum, µs, if known); for the
    open last bin, max_value (or that bin's lower edge when unknown). None when empty."""
    n = hist_total(hist)
    if n == 0:
        return None
    need = quantile_rank(p, n, exact)
    seen = 0
    for b in sorted(hist):
        seen += hist[b]
        if seen >= need:
            if b >= LAST_BIN:
                return max_value if max_value is not None else float(b)
            edge = float(b + 1)
            return min(edge, max_value) if max_value is not None else edge
    raise AssertionError("unreachable: rank beyond the total")


def count_at_least(hist, threshold_us):
    """Samples in bins at or above threshold_us (i.e. >= threshold to the bin)."""
    return sum(c for b, c in hist.items() if b >= threshold_us)


def hist_max(hist):
    """Upper bound of the largest sample known from the bins alone (µs), None when empty."""
    return float(max(hist) + 1) if hist else None


def stats(hist, max_value=None, period=False):
    """Samples, p50/p99/p99.9/max (µs) and counts >= 0.5 and >= 1 ms of one histogram. For a
    histogram of periods (period=True), 'late' means >= 2 ms (a period 1 ms too long)."""
    n = hist_total(hist)
    mx = max_value if max_value is not None else hist_max(hist)
    ge_1ms = count_at_least(hist, PERIOD_US)
    ge_half = count_at_least(hist, PERIOD_US // 2)
    extra = {}
    if period:
        late = count_at_least(hist, 2 * PERIOD_US)
        extra = {"ge_2ms": late, "ge_2ms_rate": late / n if n else None}
    return extra | {
        "samples": n,
        "p50_us": percentile(hist, 0.5, mx),
        "p99_us": percentile(hist, 0.99, mx),
        "p999_us": percentile(hist, 0.999, mx),
        "max_us": mx if n else None,
        "ge_1ms": ge_1ms,
        "ge_1ms_rate": ge_1ms / n if n else None,
        "ge_half_period": ge_half,
        "ge_half_period_rate": ge_half / n if n else None,
    }
