#!/usr/bin/python3
"""Fig. 6 of the paper (§4.2, artificial singularity): the estimate sigma_hat_7 of the smallest
singular value of the augmented Jacobian and the damping factor lambda over time, with the
epsilon line and the damped intervals (sigma_hat < epsilon) shaded.

Top panel: sigma_hat (linear) and lambda on the same axes; bottom panel: sigma_hat on a log
scale (how deep the dips go).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plotlib as pl  # noqa: E402

PROG = "plot_fig6.py"
NEEDS = ["t", "sigma_hat", "lambda"]


def main(argv=None):
    args = pl.parser(PROG, __doc__, epsilon=True).parse_args(argv)
    run = pl.load_csv(PROG, args.csv)
    pl.require(PROG, run, NEEDS)
    eps = pl.epsilon_of(PROG, args)
    pl.sigma_lambda_two_panels(PROG, args, run, eps, "Fig. 6")
    return 0


if __name__ == "__main__":
    sys.exit(main())
