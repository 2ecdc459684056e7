"""Aggregates a scripts/jitter run into DIR/report.json, DIR/report.md and histogram PNGs.

usage: scripts/jitter_report.py DIR [--no-plots]   (or: python3 -m jitter_report DIR, with
       scripts/ on PYTHONPATH)

DIR holds suite.json, machine.txt and slice<k>/<case>/ for the cases
  baseline  cyclictest.json (per-thread µs histograms), cyclictest.hist, probe.txt, env.json
  loop      plant.json, plant_hist.csv (period, wakeup, rtt), controller.json,
            controller_hist.csv (compute), controller.log, probe.txt, env.json
  loaded    the same as loop, plus render.log
Histograms are 1 µs bins (bin b holds [b, b+1) µs; the last bin, 99999, holds everything
≥ 100 ms). Percentiles are exact to the bin: the p-quantile is the upper edge of the bin holding
the ⌈p·n⌉-th smallest sample (rank computed in exact rational arithmetic), capped at the exact
maximum, and the maximum itself where that bin is the open last one. This is the convention of
augtask::LatencyHistogram::PercentileNs, so single-run figures equal the processes' own.

Every input problem ends the script with a one-line message on stderr and exit code 2.

The package's modules, each one step of the report:
  histogram  1 µs histograms: totals, merges, percentiles exact to the bin, stats
  inputs     readers of the folder's files (InputError on any problem)
  probes     which real-time settings took effect (probe.txt, the processes' own lines)
  aggregate  the slices of one case summed into its figures, with the consistency checks
  targets    the suite's targets, measured
  report     the whole report (report.json's content) of one folder
  markdown   report.md
  plots      the PNGs
  cli        the command line (main)
Every name the single-file script had is importable from the package (import jitter_report).
"""

from .histogram import *  # noqa: F401,F403
from .inputs import *  # noqa: F401,F403
from .probes import *  # noqa: F401,F403
from .aggregate import *  # noqa: F401,F403
from .markdown import *  # noqa: F401,F403
from .targets import *  # noqa: F401,F403
from .report import *  # noqa: F401,F403
from .plots import *  # noqa: F401,F403
from .cli import main  # noqa: F401
# The function, not the submodule of the same name (as in the single-file script).
from .markdown import markdown  # noqa: F401,E402
