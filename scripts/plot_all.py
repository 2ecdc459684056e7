#!/usr/bin/python3
"""Makes every figure relevant to one scenario's run into RUN_DIR/figures/ and prints the
paths, one per line. Every run gets the standard figures
  errors.png          task errors, weight w, estimator error (plot_errors.py)
  joints.png          joint positions and speeds against their limits (plot_joints.py)
  sigma_lambda_w.png  sigma-hat and sigma with epsilon, lambda and w (plot_sigma_lambda_w.py)
  task_path.png       the path in the task plane, actual against desired (plot_task_path.py;
                      only with two or more task rows)
and the paper's figures when the scenario's `claims:` key names a case study:
  planar_line            -> fig2_path.png, fig3_sigma_lambda.png
  artificial_singularity -> fig5_q3_q5_q7.png, fig6_sigma_lambda.png
  kinematic_singularity  -> fig7_q3.png, fig8_sigma_first_0.5s.png
The run CSV is RUN_DIR/run.csv unless --csv is given. Exit code 2 on bad input, 1 if a figure
failed.

example: scripts/plot_all.py --run-dir out/planar2_line --scenario scenarios/planar2_line.yaml \\
             --name planar2_line
"""
import argparse
import importlib
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import plotlib as pl  # noqa: E402

PROG = "plot_all.py"
FIGURES = {
    "planar_line": [("plot_fig2", "fig2_path.png"), ("plot_fig3", "fig3_sigma_lambda.png")],
    "artificial_singularity": [("plot_fig5", "fig5_q3_q5_q7.png"),
                               ("plot_fig6", "fig6_sigma_lambda.png")],
    "kinematic_singularity": [("plot_fig7", "fig7_q3.png"),
                              ("plot_fig8", "fig8_sigma_first_0.5s.png")],
}
ALWAYS = [("plot_errors", "errors.png"), ("plot_joints", "joints.png"),
          ("plot_sigma_lambda_w", "sigma_lambda_w.png"), ("plot_task_path", "task_path.png")]


def main(argv=None):
    p = argparse.ArgumentParser(prog=PROG, description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--run-dir", required=True, metavar="DIR",
                   help="run directory (out/NAME); figures go to DIR/figures/")
    p.add_argument("--scenario", required=True, metavar="YAML", help="the run's scenario YAML")
    p.add_argument("--name", required=True, metavar="NAME",
                   help="run name used in the figure titles (e.g. the scenario name)")
    p.add_argument("--csv", metavar="FILE", help="run CSV (default: DIR/run.csv)")
    args = p.parse_args(argv)

    if not os.path.isdir(args.run_dir):
        pl.fail(PROG, "no run directory %s" % args.run_dir)
    csv_path = args.csv or os.path.join(args.run_dir, "run.csv")
    if not os.path.isfile(csv_path):
        pl.fail(PROG, "no run CSV %s" % csv_path)
    sc = pl.load_scenario(PROG, args.scenario)
    claims = sc.claims
    figs = FIGURES.get(claims, [])
    always = ALWAYS
    with open(csv_path) as f:
        header = f.readline().strip().split(",")
    if sum(1 for c in header if c.startswith("xd_")) < 2:  # no plane to draw
        always = [f for f in ALWAYS if f[0] != "plot_task_path"]
    fig_dir = os.path.join(args.run_dir, "figures")
    try:
        os.makedirs(fig_dir, exist_ok=True)
    except OSError as e:
        pl.fail(PROG, "cannot create %s: %s" % (fig_dir, e.strerror or e))

    failed = []
    for module, png in figs + always:
        out = os.path.join(fig_dir, png)
        fig_args = ["--csv", csv_path, "--out", out, "--scenario", args.scenario,
                    "--name", args.name]
        analysis = os.path.join(args.run_dir, "analysis.csv")  # augtask-report --analysis-csv
        if module == "plot_fig8" and os.path.exists(analysis):
            fig_args += ["--analysis", analysis]
        mod = importlib.import_module(module)
        try:
            rc = mod.main(fig_args)
        except SystemExit as e:  # the script printed its own message
            rc = e.code if isinstance(e.code, int) else 1
        if rc:
            failed.append((png, rc))
        else:
            print(out)
        sys.stdout.flush()
    if failed:
        sys.stderr.write("%s: %d figure(s) failed: %s\n"
                         % (PROG, len(failed), ", ".join(f for f, _ in failed)))
        return 2 if all(rc == 2 for _, rc in failed) else 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
