"""python3 -m jitter_report DIR [--no-plots] (scripts/ on PYTHONPATH), or python3 scripts/jitter_report."""

import os
import sys

if not __package__:
    # Run as a folder (python3 scripts/jitter_report): import the package from scripts/, not the
    # modules from inside it.
    sys.path[0] = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

from jitter_report.cli import main  # noqa: E402

sys.exit(main())
