#!/usr/bin/python3
"""Shared helpers for the scripts/plot_*.py figure scripts.

Run CSVs come from `augtask-offline --csv` or `augtask-log2csv` (out/NAME/run.csv): columns
t, q1..qn, then per task row R: xd_R, x_R, e_R; then e_pos, e_rot, e_c, sigma_hat, sigma,
lambda, w, status (see analysis/run_record.h).

Every input problem (missing or unreadable file, missing column, bad number, bad scenario)
ends the script with a one-line message on stderr and exit code 2, never a traceback.
"""

import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys

import numpy as np

_plt = None


def pyplot():
    """matplotlib.pyplot with the Agg backend, imported on first use (so that bad input is
    reported fast, before the slow matplotlib import)."""
    global _plt
    if _plt is None:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot
        _plt = matplotlib.pyplot
    return _plt

FIGSIZE = (6.4, 4.8)  # inches; at DPI this gives 640x480 px
DPI = 100
LOG_FLOOR = 1e-16  # zeros are clipped to this on log-scale axes

# Colours used consistently across the figures.
C_SIGMA_HAT = "tab:blue"
C_SIGMA = "tab:green"
C_LAMBDA = "tab:red"
C_EPS = "0.35"
C_W = "tab:purple"
SHADE = dict(color="tab:orange", alpha=0.12, lw=0)


class InputError(Exception):
    """A problem with the script's input; main() turns it into message + exit 2."""


def fail(prog, message):
    """Prints 'prog: message' on stderr and exits 2."""
    sys.stderr.write("%s: %s\n" % (prog, message))
    sys.stderr.flush()
    raise SystemExit(2)


def parser(prog, description, epsilon=False):
    """An argparse parser with the common options --csv, --out, --scenario, --title."""
    p = argparse.ArgumentParser(prog=prog, description=description)
    p.add_argument("--csv", required=True, metavar="FILE",
                   help="run CSV (augtask-offline --csv, or out/NAME/run.csv)")
    p.add_argument("--out", required=True, metavar="PNG", help="output PNG file")
    p.add_argument("--scenario", metavar="YAML",
                   help="scenario YAML (for epsilon and the scenario name)")
    p.add_argument("--title", metavar="TEXT", help="figure title (default: a descriptive one)")
    p.add_argument("--name", metavar="NAME",
                   help="run name in the default title (default: the scenario's name, else "
                        "the CSV file name)")
    if epsilon:
        p.add_argument("--epsilon", type=float, metavar="EPS",
                       help="size of the singular region epsilon (default: solver.epsilon "
                            "from --scenario)")
    return p


class Run:
    """A run CSV loaded as columns: run['t'] is a numpy array; run.path, run.names."""

    def __init__(self, path, names, columns):
        self.path = path
        self.names = names
        self.columns = columns

    def __getitem__(self, name):
        return self.columns[name]

    def __contains__(self, name):
        return name in self.columns

    def joints(self):
        """Joint column names q1..qn (in order)."""
        return [n for n in self.names if re.fullmatch(r"q\d+", n)]

    def task_rows(self):
        """Task row names R (in CSV order) for which xd_R, x_R, e_R are present."""
        return [n[3:] for n in self.names
                if n.startswith("xd_") and "x_" + n[3:] in self and "e_" + n[3:] in self]

    def has_orientation_rows(self):
        return any(re.fullmatch(r"r[xyz]", r) for r in self.task_rows())


def load_csv(prog, path):
    """Reads a run CSV into a Run; exits 2 with a message on any problem."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        fail(prog, "cannot read %s: %s" % (path, e.strerror or e))
    except (UnicodeDecodeError, csv.Error) as e:
        fail(prog, "cannot read %s: not a text CSV (%s)" % (path, e))
    rows = [r for r in rows if r and any(c.strip() for c in r)]
    if not rows:
        fail(prog, "%s is empty (no header line)" % path)
    names = [c.strip() for c in rows[0]]
    if len(set(names)) != len(names):
        dup = sorted({n for n in names if names.count(n) > 1})
        fail(prog, "%s has duplicate column(s) %s" % (path, ", ".join(dup)))
    data = rows[1:]
    if not data:
        fail(prog, "%s has a header but no data rows" % path)
    values = np.empty((len(data), len(names)))
    for i, r in enumerate(data):
        if len(r) != len(names):
            fail(prog, "%s line %d has %d fields, the header has %d"
                 % (path, i + 2, len(r), len(names)))
        for j, cell in enumerate(r):
            try:
                values[i, j] = float(cell)
            except ValueError:
                fail(prog, "%s line %d column %s: '%s' is not a number"
                     % (path, i + 2, names[j], cell.strip()))
    return Run(path, names, {n: values[:, j] for j, n in enumerate(names)})


def require(prog, run, needed, what=None):
    """Exits 2 unless every column in `needed` is present:
    'prog: FILE lacks column(s) a, b (needs ...)'."""
    missing = [c for c in needed if c not in run]
    if missing:
        fail(prog, "%s lacks column(s) %s (needs %s)"
             % (run.path, ", ".join(missing), what or ", ".join(needed)))


# --- the scenario, as the one loader reads it (augtask-scenario --json; never the YAML here) ----

def scenario_tool():
    """Path of augtask-scenario: $AUGTASK_BUILD/tools, else <repo>/build/tools."""
    build = os.environ.get("AUGTASK_BUILD") or os.path.join(
        os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "build")
    return os.path.join(build, "tools", "augtask-scenario")


def scenario_json(path):
    """The loaded scenario as a dict; raises ValueError with the loader's message."""
    tool = scenario_tool()
    if not os.access(tool, os.X_OK):
        raise ValueError("%s missing: build first (scripts/test)" % tool)
    p = subprocess.run([tool, "--json", path], capture_output=True, text=True)
    if p.returncode != 0:
        raise ValueError(p.stderr.strip().replace("augtask-scenario: error: ", "") or
                         "augtask-scenario failed")
    return json.loads(p.stdout)


class Scenario:
    def __init__(self, path, data):
        self.path = path
        self.data = data

    @property
    def name(self):
        return self.data["name"]

    @property
    def claims(self):
        return self.data["claims"] or None

    @property
    def epsilon(self):
        return float(self.data["solver"]["epsilon"])

    def constraint_rows(self):
        """Task components whose priority is 'constraint', or None."""
        rows = [t["component"] for t in self.data["tasks"] if t["priority"] == "constraint"]
        return rows or None


def load_scenario(prog, path):
    try:
        return Scenario(path, scenario_json(path))
    except ValueError as e:
        fail(prog, "cannot read scenario %s: %s" % (path, e))


def epsilon_of(prog, args, required=True):
    """epsilon from --epsilon, else from --scenario's solver.epsilon; exits 2 if required and
    neither gives one."""
    eps = getattr(args, "epsilon", None)
    if eps is None and args.scenario:
        sc = load_scenario(prog, args.scenario)
        eps = sc.epsilon
    if eps is None and required:
        fail(prog, "needs epsilon: give --scenario YAML or --epsilon EPS")
    if eps is not None and not (eps > 0 and math.isfinite(eps)):
        fail(prog, "epsilon must be a positive number, got %g" % eps)
    return eps


def scenario_name(prog, args, run):
    if getattr(args, "name", None):
        return args.name
    if args.scenario:
        n = load_scenario(prog, args.scenario).name
        if n:
            return n
    return os.path.splitext(os.path.basename(run.path))[0]


def constraint_unit(prog, args, run):
    """'rad' if the constraint rows are joints (q*), 'm' if Cartesian positions, else '' ."""
    rows = None
    if args.scenario:
        rows = load_scenario(prog, args.scenario).constraint_rows()
    if rows is None:
        rows = [r for r in run.task_rows() if re.fullmatch(r"q\d+", r)]
    if not rows:
        return ""
    if all(re.fullmatch(r"q\d+|r[xyz]", r) for r in rows):
        return "rad"
    if all(r in ("x", "y", "z") for r in rows):
        return "m"
    return ""


# --- plotting helpers ---------------------------------------------------------------------------

def intervals(t, mask):
    """(start, end) times of the runs of True in mask (end = first t after the run, or t[-1])."""
    out = []
    m = np.asarray(mask, dtype=bool)
    if not m.any():
        return out
    d = np.diff(np.concatenate(([0], m.astype(int), [0])))
    starts = np.flatnonzero(d == 1)
    ends = np.flatnonzero(d == -1)
    for s, e in zip(starts, ends):
        out.append((t[s], t[e] if e < len(t) else t[-1]))
    return out


def shade_singular(ax, run, eps, label=True):
    """Shades the time intervals where sigma_hat < eps (damping active); returns the count."""
    if eps is None or "sigma_hat" not in run:
        return 0
    iv = intervals(run["t"], run["sigma_hat"] < eps)
    for k, (a, b) in enumerate(iv):
        ax.axvspan(a, b, label=(r"$\hat\sigma < \epsilon$ (damped)" if label and k == 0
                                else None), **SHADE)
    return len(iv)


def positive_for_log(y, floor=LOG_FLOOR):
    """abs(y) with zeros (and anything below floor) clipped to floor, NaN kept."""
    a = np.abs(np.asarray(y, dtype=float))
    return np.where(a < floor, floor, a)


def new_figure(nrows=1, height=None, sharex=True, **kw):
    fig, axes = pyplot().subplots(nrows, 1, figsize=(FIGSIZE[0], height or FIGSIZE[1]),
                             dpi=DPI, sharex=sharex, squeeze=False, **kw)
    return fig, list(axes[:, 0])


def save(prog, fig, out):
    d = os.path.dirname(os.path.abspath(out))
    if not os.path.isdir(d):
        fail(prog, "cannot write %s: no directory %s" % (out, d))
    fig.tight_layout()
    try:
        fig.savefig(out, dpi=DPI, format="png")
    except (OSError, ValueError) as e:
        fail(prog, "cannot write %s: %s" % (out, getattr(e, "strerror", None) or e))
    finally:
        pyplot().close(fig)


def finish_time_axis(ax, t0=None, t1=None):
    ax.set_xlabel("t (s)")
    if t0 is not None and t1 is not None and t1 > t0:
        ax.set_xlim(t0, t1)
    ax.grid(True, alpha=0.3)


def sigma_symbol(run, exact=False):
    """Mathtext for sigma_hat_n (or sigma_n), n = number of joint columns."""
    n = len(run.joints()) or "n"
    return (r"$\sigma_{%s}$" if exact else r"$\hat\sigma_{%s}$") % n


def sigma_lambda_two_panels(prog, args, run, eps, figname, log_sigma=True):
    """Figs. 3 and 6: sigma_hat (top, with epsilon; log or linear) and lambda (bottom) over
    time; damped intervals (sigma_hat < epsilon) shaded in both."""
    t, s, lam = run["t"], run["sigma_hat"], run["lambda"]
    fig, (a1, a2) = new_figure(2)
    sh = sigma_symbol(run)
    n_iv = shade_singular(a1, run, eps)
    shade_singular(a2, run, eps, label=False)
    a1.plot(t, positive_for_log(s) if log_sigma else s, color=C_SIGMA_HAT, lw=1.6,
            label=sh + " (estimate)")
    a1.axhline(eps, color=C_EPS, ls="--", lw=1.2, label=r"$\epsilon$ = %g" % eps)
    if log_sigma:
        a1.set_yscale("log")
        lo = max(np.nanmin(positive_for_log(s)), LOG_FLOOR)
        a1.set_ylim(lo / 3, max(np.nanmax(s), eps) * 3)
        a1.set_ylabel(sh + " (log scale)")
    else:
        a1.set_ylim(bottom=0)
        a1.set_ylabel(sh)
    a1.legend(loc="best", fontsize=8, framealpha=0.9)
    finish_time_axis(a1)
    a1.set_xlabel("")
    a2.plot(t, lam, color=C_LAMBDA, lw=1.6, label=r"$\lambda$ (damping)")
    lmax = np.nanmax(lam)
    a2.set_ylim(-0.05 * max(lmax, eps), 1.15 * max(lmax, 1e-12))
    a2.set_ylabel(r"$\lambda$")
    a2.legend(loc="best", fontsize=8, framealpha=0.9)
    finish_time_axis(a2, t[0], t[-1])
    title = args.title or "%s - %s: %s and $\\lambda$ (%d damped interval%s)" % (
        figname, scenario_name(prog, args, run), sh, n_iv, "" if n_iv == 1 else "s")
    a1.set_title(title, fontsize=11)
    save(prog, fig, args.out)


def angle_scale(values):
    """(factor, unit) to show small angles readably: mrad below 0.05 rad, else rad."""
    a = np.nanmax(np.abs(values)) if np.size(values) else 0.0
    if a > 0 and a < 0.05:
        if a < 5e-5:
            return 1e6, "µrad"
        return 1e3, "mrad"
    return 1.0, "rad"
