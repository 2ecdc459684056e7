#!/usr/bin/python3
"""Fig. 3 of the paper (§4.1): the estimate sigma_hat of the smallest singular value of the
augmented Jacobian and the damping factor lambda over time, with the epsilon line.

Top panel: sigma_hat on a log scale with epsilon (damped intervals shaded); bottom panel:
lambda on a linear scale.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plotlib as pl  # noqa: E402

PROG = "plot_fig3.py"
NEEDS = ["t", "sigma_hat", "lambda"]


def main(argv=None):
    args = pl.parser(PROG, __doc__, epsilon=True).parse_args(argv)
    run = pl.load_csv(PROG, args.csv)
    pl.require(PROG, run, NEEDS)
    eps = pl.epsilon_of(PROG, args)
    pl.sigma_lambda_two_panels(PROG, args, run, eps, "Fig. 3")
    return 0


if __name__ == "__main__":
    sys.exit(main())
