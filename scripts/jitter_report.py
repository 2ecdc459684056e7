#!/usr/bin/python3
"""scripts/jitter_report.py DIR [--no-plots]: the command line of the jitter_report package
(scripts/jitter_report/, which `import jitter_report` finds first); see its __init__.py."""

import sys

from jitter_report.cli import main

if __name__ == "__main__":
    sys.exit(main())
