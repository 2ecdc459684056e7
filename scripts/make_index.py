#!/usr/bin/python3
"""Writes out/demo/index.md and index.html for the demo's runs (scripts/demo), or with
--update-docs copies a few figures and frames into docs/ for the README."""
import argparse
import csv
import html
import math
import os
import re
import shutil
import sys

import plotlib

FIGURES = {
    "planar_line": [("fig2_path.png", "Fig. 2: end-point path in the plane"),
                    ("fig3_sigma_lambda.png", "Fig. 3: sigma-hat_2 and lambda")],
    "artificial_singularity": [("fig5_q3_q5_q7.png", "Fig. 5: q3 (and q5, q7) through the artificial singularity"),
                               ("fig6_sigma_lambda.png", "Fig. 6: sigma-hat_7 and lambda")],
    "kinematic_singularity": [("fig7_q3.png", "Fig. 7: q3 from the kinematic singularity"),
                              ("fig8_sigma_first_0.5s.png", "Fig. 8: all singular values of J (top), sigma_7, sigma-hat_7 and lambda, first 0.5 s")],
}
# Every run's standard figures (scripts/plot_all.py), after the paper's.
STANDARD_FIGURES = [("errors.png", "errors, weight w, and sigma-hat - sigma"),
                    ("joints.png", "joint positions and speeds against their limits"),
                    ("sigma_lambda_w.png", "sigma-hat and sigma with epsilon, lambda and w"),
                    ("task_path.png", "the path in the task plane, actual against desired")]
# The ablations (scripts/demo's run_ablations, docs/claims.md): one table and two figures per case.
COMPARISON_FIGURES = [("variants_overlay.png", "solver variants overlaid: ‖e_p‖, ‖e_C‖, joint speed"),
                      ("accuracy_split.png", "user-defined accuracy: the damping error of eq. (17), "
                                             "end-effector vs constraint part, WDLS and plain DLS")]
NOTES = {
    "kinematic_singularity":
        "Fig. 8 as the paper describes it: the paper's text has the wrist/shoulder singular value "
        "rise fast and the one associated with the constraint become the smallest, with sigma-hat "
        "visibly off sigma. With the paper's start configuration no crossing occurs here: sigma_7 "
        "(the wrist/shoulder one) rises linearly and stays the smallest, sigma_6 stays ~0.4 above "
        "it (finding rows of the table, top panel of the figure). Our sigma-hat tracks the minimum "
        "over all columns of the warm-started Jacobi basis (one sweep per 1 ms tick), so it "
        "follows sigma_n to rounding and cannot lag behind a crossing as an estimate that follows "
        "one fixed (last) singular vector would (docs/claims.md).",
}


def md_cells(line):
    """The cells of one Markdown table row: split at the pipes that are not escaped (\\|), each
    cell stripped and unescaped."""
    row = line.strip()
    row = row[1:] if row.startswith("|") else row
    row = row[:-1] if row.endswith("|") and not row.endswith("\\|") else row
    return [c.strip().replace("\\|", "|") for c in re.split(r"(?<!\\)\|", row)]


def md_rows(text):
    """The rows of the Markdown tables in text (separator rows left out), as lists of cells."""
    return [md_cells(line) for line in text.splitlines()
            if line.strip().startswith("|") and not set(line.strip()) <= set("|-: ")]


def result_class(cell):
    """ class='FAIL' on a result cell that failed (drawn red), nothing on any other cell."""
    return " class='FAIL'" if cell.split(" ")[0] == "FAIL" else ""


def md_to_html(text):
    """A report's Markdown (tables and paragraphs, as augtask-report and scripts/run write it) as
    HTML: a table for each run of table rows, a paragraph for each other block of lines."""
    out, table, para = [], [], []
    def flush():
        if table:
            rows = []
            for k, cells in enumerate(table):
                tag = "th" if k == 0 else "td"
                rows.append("<tr>" + "".join(f"<{tag}{result_class(c)}>{html.escape(c)}</{tag}>"
                                             for c in cells) + "</tr>")
            out.append("<table>" + "".join(rows) + "</table>")
            table.clear()
        if para:
            text = html.escape(" ".join(para))
            text = re.sub(r"\*\*(.+?)\*\*", r"<b>\1</b>", text)
            out.append("<p>" + re.sub(r"`(.+?)`", r"<code>\1</code>", text) + "</p>")
            para.clear()
    for line in text.splitlines():
        stripped = line.strip()
        if stripped.startswith("|"):
            if para:
                flush()
            if not set(stripped) <= set("|-: "):
                table.append(md_cells(stripped))
        elif stripped:
            if table:
                flush()
            para.append(stripped.lstrip("#").strip())
        else:
            flush()
    flush()
    return "\n".join(out)


def scenario_keys(path):
    """claims, description and epsilon of a scenario, from the one loader (augtask-scenario)."""
    data = plotlib.scenario_json(path)
    return {"claims": data["claims"], "description": data["description"],
            "epsilon": float(data["solver"]["epsilon"])}


def singular_moment(run_csv, epsilon):
    """Sim time of the first sigma-hat < epsilon after the first 10% of the run (else the first)."""
    rows = list(csv.DictReader(open(run_csv)))
    times = [float(r["t"]) for r in rows if float(r["sigma_hat"]) < epsilon]
    if not times:
        return None
    late = [t for t in times if t > 0.1 * float(rows[-1]["t"])]
    return (late or times)[0]


def singular_still(run_dir):
    """The renderer's singular-moment still (augtask-render: the first tick with sigma-hat < eps,
    its own sigma-hat, eps, lambda and w on the overlay, the row "singular" of frames.csv), as
    (caption, path relative to the run folder), or None."""
    table = os.path.join(run_dir, "frames.csv")
    if not os.path.exists(os.path.join(run_dir, "singular_moment.png")) or not os.path.exists(table):
        return None
    for r in csv.DictReader(open(table)):
        if r["frame"] == "singular":
            return (f"singular moment: first tick with sigma-hat < eps, t = {float(r['t']):.3f} s "
                    f"(sigma-hat {float(r['sigma_hat']):.5f} < eps {float(r['epsilon']):g}, "
                    f"lambda {float(r['lambda']):.5f}, w {float(r['w']):.4f})",
                    "singular_moment.png")
    return None


def frames_for(run_dir, t_singular, fps=30):
    """(caption, path relative to the run folder) of the start, singular-moment and end pictures."""
    frames = sorted(f for f in os.listdir(os.path.join(run_dir, "frames"))
                    if f.startswith("frame_") and f.endswith(".png")) \
        if os.path.isdir(os.path.join(run_dir, "frames")) else []
    if not frames:
        return []
    picks = [("start", "frames/" + frames[0])]
    still = singular_still(run_dir)
    if still:
        picks.append(still)
    elif t_singular is not None:
        # No still (a live render): the first frame at or after the tick, which shows a later one.
        k = min(int(math.ceil(t_singular * fps - 1e-9)), len(frames) - 1)
        picks.append((f"near the singular moment, t = {t_singular:.3f} s (frame {k})", "frames/" + frames[k]))
    picks.append(("end", "frames/" + frames[-1]))
    return picks


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", required=True, help="demo output folder (holds one folder per scenario)")
    ap.add_argument("--mode", default="lockstep")
    ap.add_argument("--commit", default="unknown")
    ap.add_argument("--update-docs", metavar="DOCS", help="copy README pictures into this folder")
    ap.add_argument("scenarios", nargs="+")
    a = ap.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

    if a.update_docs:
        os.makedirs(a.update_docs, exist_ok=True)
        for name in a.scenarios:
            run_dir = os.path.join(a.out, name)
            keys = scenario_keys(os.path.join(root, "scenarios", name + ".yaml"))
            for fig, _ in FIGURES.get(keys["claims"], []):
                src = os.path.join(run_dir, "figures", fig)
                if os.path.exists(src):
                    shutil.copy(src, os.path.join(a.update_docs, f"{name}_{fig}"))
            picks = frames_for(run_dir, singular_moment(os.path.join(run_dir, "run.csv"), keys["epsilon"]))
            if len(picks) >= 2:
                shutil.copy(os.path.join(run_dir, picks[1][1]), os.path.join(a.update_docs, f"{name}_frame.png"))
        with open(os.path.join(a.update_docs, "SOURCE.md"), "w") as f:
            f.write(f"Made by `scripts/demo --update-docs` (the only way to make them) from commit {a.commit}.\n")
        print(f"make_index: updated {a.update_docs}")
        return 0

    md = [f"# augtask demo ({a.mode})", "",
          f"The paper's case studies run through `augtask-plant` and `augtask-controller` over LCM "
          f"(commit {a.commit}). Every claim is computed from this run's CSV.", ""]
    body = []
    for name in a.scenarios:
        run_dir = os.path.join(a.out, name)
        keys = scenario_keys(os.path.join(root, "scenarios", name + ".yaml"))
        report = open(os.path.join(run_dir, "report.md")).read().strip() \
            if os.path.exists(os.path.join(run_dir, "report.md")) else "(no report)"
        figs = [(f, cap) for f, cap in FIGURES.get(keys["claims"], [])] + STANDARD_FIGURES
        picks = frames_for(run_dir, singular_moment(os.path.join(run_dir, "run.csv"), keys["epsilon"]))
        md += [f"## {name}", "", keys["description"], "", report, ""]
        if keys["claims"] in NOTES:
            md += [NOTES[keys["claims"]], ""]
        comparison = os.path.join(run_dir, "comparison.md")
        if os.path.exists(comparison):
            md += [f"### {name}: solver variants (lockstep, same processes)", "",
                   f"[comparison table]({name}/comparison.md)", "",
                   open(comparison).read().strip(), ""]
            for f, cap in COMPARISON_FIGURES:
                if os.path.exists(os.path.join(run_dir, "figures", f)):
                    md += [f"![{cap}]({name}/figures/{f})", ""]
        physics = os.path.join(run_dir, "computed_torque", "report.md")
        if os.path.exists(physics):
            md += ["With the physics servo (`--servo computed_torque`, lockstep; docs/plant.md says which "
                   "targets the URDF's efforts put out of reach):", "", open(physics).read().strip(), ""]
        for f, cap in figs:
            if os.path.exists(os.path.join(run_dir, "figures", f)):
                md += [f"![{cap}]({name}/figures/{f})", ""]
        if os.path.exists(os.path.join(run_dir, "video.mp4")):
            md += [f"Video: [{name}/video.mp4]({name}/video.mp4)", ""]
        for cap, frame in picks:
            md += [f"![{cap}]({name}/{frame})", ""]
        md += [f"Run directory: `{name}/` (log.lcm, run.csv, states.csv, summary.json, logs).", ""]
        body.append((name, keys, report, figs, picks))
    with open(os.path.join(a.out, "index.md"), "w") as f:
        f.write("\n".join(md) + "\n")

    h = ["<!doctype html><meta charset='utf-8'><title>augtask demo</title>",
         "<meta name='viewport' content='width=device-width'>",
         "<style>body{font-family:sans-serif;max-width:1000px;margin:auto;padding:0 8px}"
         "table{border-collapse:collapse;max-width:100%}"
         "td,th{border:1px solid #aaa;padding:3px 6px;overflow-wrap:break-word}"
         "td:last-child{white-space:nowrap}"
         "img,video{max-width:100%;display:block;margin:6px 0}"
         ".FAIL,.no{color:#b00;font-weight:bold}.yes{color:#060;font-weight:bold}</style>",
         f"<h1>augtask demo ({html.escape(a.mode)})</h1>"
         f"<p>The paper's case studies run through augtask-plant and augtask-controller over LCM "
         f"(commit {html.escape(a.commit)}); every claim is computed from the run's own CSV.</p>"]
    # The summary first: each case reproduced or not, its headline figure and its video.
    h.append("<h2 id='summary'>Summary</h2><table><tr><th>case</th><th>reproduced</th>"
             "<th>headline</th><th>video</th></tr>")
    for name, keys, report, figs, picks in body:
        claims = [r for r in md_rows(report) if r and r[0] != "claim" and len(r) >= 5]
        checked = [r for r in claims if r[4] != "finding"]
        failed = [r for r in checked if r[4] != "pass"]
        verdict = ("<span class='no'>no</span>" if failed else "<span class='yes'>yes</span>") + \
            f" ({len(checked) - len(failed)} of {len(checked)} claims pass)"
        headline = html.escape(f"{checked[0][0]}: {checked[0][2]}") if checked else ""
        video = f"<a href='{name}/video.mp4'>video.mp4</a>" \
            if os.path.exists(os.path.join(a.out, name, "video.mp4")) else "-"
        h.append(f"<tr><td><a href='#{html.escape(name)}'>{html.escape(name)}</a></td><td>{verdict}</td>"
                 f"<td>{headline}</td><td>{video}</td></tr>")
    h.append("</table>")
    for name, keys, report, figs, picks in body:
        if os.path.exists(os.path.join(a.out, name, "video.mp4")) and picks:
            h.append(f"<p>{html.escape(name)}:</p><video controls src='{name}/video.mp4' "
                     f"poster='{name}/{picks[0][1]}' width='640'></video>")
            break
    for name, keys, report, figs, picks in body:
        h.append(f"<h2 id='{html.escape(name)}'>{html.escape(name)}</h2>"
                 f"<p>{html.escape(keys['description'])}</p>")
        h.append(md_to_html(report))
        if keys["claims"] in NOTES:
            h.append(f"<p>{html.escape(NOTES[keys['claims']])}</p>")
        comparison = os.path.join(a.out, name, "comparison.md")
        if os.path.exists(comparison):
            h.append(f"<h3>{html.escape(name)}: solver variants</h3>"
                     f"<p><a href='{name}/comparison.md'>comparison table</a></p>")
            h.append(md_to_html(open(comparison).read()))
            for f, cap in COMPARISON_FIGURES:
                if os.path.exists(os.path.join(a.out, name, "figures", f)):
                    h.append(f"<p>{html.escape(cap)}</p><img src='{name}/figures/{f}'>")
        physics = os.path.join(a.out, name, "computed_torque", "report.md")
        if os.path.exists(physics):
            h.append("<p>With the physics servo (computed torque, lockstep; see docs/plant.md):</p>")
            h.append(md_to_html(open(physics).read()))
        for f, cap in figs:
            if os.path.exists(os.path.join(a.out, name, "figures", f)):
                h.append(f"<p>{html.escape(cap)}</p><img src='{name}/figures/{f}'>")
        if os.path.exists(os.path.join(a.out, name, "video.mp4")):
            h.append(f"<video controls src='{name}/video.mp4' width='640'></video>")
        for cap, frame in picks:
            h.append(f"<p>{html.escape(cap)}</p><img src='{name}/{frame}'>")
    with open(os.path.join(a.out, "index.html"), "w") as f:
        f.write("\n".join(h) + "\n")
    print(f"make_index: {os.path.join(a.out, 'index.md')} and index.html")
    return 0


if __name__ == "__main__":
    sys.exit(main())
