"""The command line: scripts/jitter_report.py DIR [--no-plots] (or python3 -m jitter_report)."""

import argparse
import json
import os
import sys

from . import __doc__ as PACKAGE_DOC
from .inputs import InputError
from .markdown import markdown
from .plots import plot_all
from .report import build_report


def main(argv=None):
    ap = argparse.ArgumentParser(description=PACKAGE_DOC.split("\n\n")[0])
    ap.add_argument("dir", help="the scripts/jitter output folder")
    ap.add_argument("--no-plots", action="store_true", help="skip the PNGs")
    args = ap.parse_args(argv)
    try:
        if not os.path.isdir(args.dir):
            raise InputError(f"no folder {args.dir}")
        rep, hists = build_report(args.dir)
        rep["plots"] = [] if args.no_plots else plot_all(args.dir, hists, rep)
        with open(os.path.join(args.dir, "report.json"), "w") as f:
            json.dump(rep, f, indent=1, sort_keys=False)
            f.write("\n")
        md = markdown(rep)
        if rep["plots"]:
            md += "\n" + " ".join(f"![{p}]({p})" for p in rep["plots"]) + "\n"
        with open(os.path.join(args.dir, "report.md"), "w") as f:
            f.write(md)
    except InputError as e:
        print(f"jitter_report: {e}", file=sys.stderr)
        return 2
    # The tables (everything up to the reading guide) on stdout.
    print(md.split("How to read it.")[0].rstrip())
    print(f"\njitter_report: wrote {args.dir}/report.json, report.md"
          + (", " + ", ".join(rep["plots"]) if rep["plots"] else ""))
    if not rep["checks"]["all_ok"]:
        print("jitter_report: consistency checks failed: " + ", ".join(rep["checks"]["failed"]),
              file=sys.stderr)
        return 1
    return 0
