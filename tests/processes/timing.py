"""Timing assertions judged against the machine's own baseline, measured in the same run.

A process test checks two kinds of things: functional promises (survival, refusals, nothing
unsafe applied, no allocation, files complete), which must hold on any machine and are plain
asserts, and timing figures (deadlines kept, round trips, no watchdog trip beyond the machine's
own stalls), which only mean something while the machine can keep its own deadlines. The
baseline is lib.sh's stall probe: a priority-99 cyclictest on every CPU for the whole test. Its
rate of wake-ups 1 ms or more late is the machine's noise.

    timing = TimingChecks.from_probe(f"{work}/stalls.hist")
    timing.check(share >= 0.95, f"only {share:.2%} of states answered before the next tick")
    timing.finish()   # last: exit 0 (held), 1 (missed on a quiet machine) or 77 (skipped)

finish() passes when every timing check held, noisy machine or not (the loop kept its figures
anyway); fails when one missed while the baseline stayed at or below NOISE_THRESHOLD; and when
one missed on a noisier machine it prints "SKIP: ..." with the measured baseline and exits 77,
ctest's skip code for these tests (SKIP_RETURN_CODE), so a noisy run is never a failure and
never a silent pass. Call it after every functional assert.

AUGTASK_NOISE_THRESHOLD overrides the threshold (a fraction: 0.01 is 1 %); AUGTASK_FAKE_BASELINE
names a histogram to judge against instead of the probe's (the tests of this mechanism write one
with write_fake_histogram)."""
import os
import sys

from stalls import machine_stalls, describe

NOISE_THRESHOLD = 0.01  # a baseline with more than 1 % of wake-ups >= 1 ms late is too noisy
SKIP_CODE = 77


def late_rate(path, late_us=1000):
    """(late, samples, per-CPU rates) of a cyclictest --histfile: wake-ups >= late_us late
    (the overflows past the histogram's end included) over all wake-ups, all CPUs together."""
    rows = []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        fields = line.split()
        rows.append((int(fields[0]), [int(x) for x in fields[1:]]))
    stalls = machine_stalls(path)
    ncpu = len(stalls["episodes"])
    late = [0] * ncpu
    total = [0] * ncpu
    for us, counts in rows:
        for cpu, n in enumerate(counts[:ncpu]):
            total[cpu] += n
            if us >= late_us:
                late[cpu] += n
    for cpu, n in enumerate(stalls["episodes"]):
        late[cpu] += n
        total[cpu] += n
    rates = [lt / t if t else 0.0 for lt, t in zip(late, total)]
    return sum(late), sum(total), rates


def write_fake_histogram(path, rate, samples=5000, ncpu=2, late_us=1500, limit_us=40000):
    """A cyclictest-format histogram of `samples` wake-ups per CPU with `rate` of them late_us
    late and the rest at 20 us, ending at limit_us as lib.sh's probe does: a baseline as quiet
    or as noisy as a test of this module needs."""
    late = round(samples * rate)
    limit = max(limit_us, late_us + 1)
    with open(path, "w") as f:
        f.write("# Histogram\n")
        for us in range(limit):
            n = samples - late if us == 20 else late if us == late_us else 0
            f.write(f"{us:06d} " + "\t".join(f"{n:06d}" for _ in range(ncpu)) + "\n")
        f.write("# Total: " + " ".join(f"{samples:09d}" for _ in range(ncpu)) + "\n")
        f.write("# Min Latencies: " + " ".join("00020" for _ in range(ncpu)) + "\n")
        f.write("# Max Latencies: " + " ".join(f"{late_us if late else 20:05d}"
                                               for _ in range(ncpu)) + "\n")
        f.write("# Histogram Overflows: " + " ".join("00000" for _ in range(ncpu)) + "\n")


class TimingChecks:
    """Collects a test's timing checks; finish() judges them against the baseline."""

    def __init__(self, hist_path, source="priority-99 probe"):
        fake = os.environ.get("AUGTASK_FAKE_BASELINE")
        self.source = source  # what measured the baseline, for the verdict's line
        self.faked = bool(fake)
        self.path = fake or hist_path
        self.threshold = float(os.environ.get("AUGTASK_NOISE_THRESHOLD", NOISE_THRESHOLD))
        self.stalls = machine_stalls(self.path)
        self.late, self.samples, self.rates = late_rate(self.path)
        self.rate = self.late / self.samples if self.samples else 0.0
        self.failed = []
        self.held = []

    @classmethod
    def from_probe(cls, hist_path):
        return cls(hist_path)

    @property
    def noisy(self):
        return self.samples == 0 or self.rate > self.threshold

    def baseline(self):
        """One line: the machine's noise in this run, as judged."""
        per_cpu = ", ".join(f"cpu{i} {100 * r:.3f}%" for i, r in enumerate(self.rates))
        source = "fake baseline " + self.path if self.faked else self.source
        return (f"baseline ({source}): {100 * self.rate:.3f}% of {self.samples} wake-ups >= 1 ms "
                f"late ({per_cpu}; threshold {100 * self.threshold:.2f}%); {describe(self.stalls)}")

    def misses_allowed(self):
        """How many events a loop may miss and still hold the machine's baseline: as many as the
        probe's wake-ups >= 1 ms late in this run (0 on a machine that kept every deadline)."""
        return self.late

    def check(self, ok, what):
        """A timing figure: recorded, judged by finish()."""
        (self.held if ok else self.failed).append(what)
        return ok

    def finish(self):
        """Prints the verdict and exits: 0 held, 1 missed on a quiet machine, 77 skipped."""
        print(self.baseline())
        if not self.failed:
            print(f"timing: {len(self.held)} check(s) held")
            sys.stdout.flush()
            sys.exit(0)
        missed = "; ".join(self.failed)
        if self.noisy:
            print(f"SKIP: timing not judged: the machine could not hold its own baseline "
                  f"({100 * self.rate:.3f}% of wake-ups >= 1 ms late > {100 * self.threshold:.2f}%); "
                  f"missed: {missed}. Functional checks passed.")
            sys.stdout.flush()
            sys.exit(SKIP_CODE)
        print(f"FAIL: timing on a quiet machine ({100 * self.rate:.3f}% <= "
              f"{100 * self.threshold:.2f}%): {missed}", file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    # python3 timing.py fake RATE OUT: writes a fake baseline histogram (see write_fake_histogram).
    # python3 timing.py rate HIST: prints the >= 1 ms rate of a histogram.
    if len(sys.argv) == 4 and sys.argv[1] == "fake":
        write_fake_histogram(sys.argv[3], float(sys.argv[2]))
    elif len(sys.argv) == 3 and sys.argv[1] == "rate":
        late, samples, rates = late_rate(sys.argv[2])
        print(f"{late / max(samples, 1):.6f}")
    else:
        sys.exit("usage: timing.py fake RATE OUT | timing.py rate HIST")
