#!/usr/bin/env python3
"""The feasibility checks at load through the Python module's ScenarioSolver (docs/scenario.md
"Feasibility at load"): more rows than joints raises, naming the file and the key; a singular
start (an elbow height constraint with the upper arm straight up) and a start inside the limits'
margin load with a UserWarning naming the key; the shipped case loads without one.

usage: scenario_feasibility_test.py BUILD_DIR SOURCE_DIR
"""
import os
import re
import sys
import tempfile
import warnings

Q3_ROW = "  - {component: q3, priority: constraint, reference: {type: constant, start: 0}}\n"
ELBOW_ROW = "  - {component: z, link: link4, priority: constraint, reference: {type: constant}}\n"
Q5_ROW = "  - {component: q5, priority: constraint, reference: {type: constant}}\n"
START = "initial_q: [0, -pi/8, 0, -3*pi/8, 0, 0, 0]"
NO_CLAIMS = ("claims: artificial_singularity", "claims: none")


def main(build, source):
    sys.path.insert(0, os.path.join(build, "python"))
    import augtask

    shipped = os.path.join(source, "scenarios/puma7_artificial.yaml")
    text = open(shipped).read().replace("../models/", os.path.join(source, "models") + "/")
    tmp = tempfile.mkdtemp()

    def edited(name, *edits):
        out = text
        for old, new in edits:
            assert old in out, f"{name}: '{old.strip()}' is not in the scenario"
            out = out.replace(old, new)
        path = os.path.join(tmp, name + ".yaml")
        open(path, "w").write(out)
        return path

    def load(path):  # (solver or None, the error's text, the UserWarnings' texts)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            try:
                solver, error = augtask.ScenarioSolver(path), ""
            except RuntimeError as e:  # the loader's std::runtime_error
                solver, error = None, str(e)
        return solver, error, [str(w.message) for w in caught
                               if issubclass(w.category, UserWarning)]

    results = []
    more = edited("more_rows", (Q3_ROW, Q3_ROW + Q5_ROW))
    _, error, _ = load(more)
    results.append((f"{more}: key 'tasks': 8 task rows on 7 joints" in error,
                    f"8 rows on 7 joints are refused naming the key ({error})"))
    elbow = edited("elbow_up", NO_CLAIMS, (Q3_ROW, ELBOW_ROW),
                   (START, "initial_q: [0, 0, 0, -3*pi/8, 0, 0, 0]"))
    solver, error, texts = load(elbow)
    results.append((solver is not None and len(texts) == 1 and
                    f"{elbow}: key 'initial_q': the start is singular" in texts[0] and
                    "link4.z" in texts[0],
                    f"the elbow-up start warns naming the key and the row ({error}{texts})"))
    margin = edited("in_margin", (START, "initial_q: [0.3, -0.6, 0.2, -3.1, 0.5, 0.8, 0.1]"))
    solver, error, texts = load(margin)
    pattern = re.escape(margin) + r": key 'initial_q\[3\]': -3.1 is inside solver.position_margin"
    results.append((solver is not None and len(texts) == 1 and re.search(pattern, texts[0]),
                    f"one UserWarning naming initial_q[3] ({error}{texts})"))
    results.append((solver is not None and solver.warnings == texts,
                    "ScenarioSolver.warnings lists the same"))
    solver, error, texts = load(shipped)
    results.append((solver is not None and not texts,
                    f"the shipped case loads without a warning ({error}{texts})"))
    for ok, what in results:
        print(("ok:  " if ok else "FAIL: ") + what)
    return 0 if all(ok for ok, _ in results) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
