#!/usr/bin/env python3
"""Checks that every #include in the tree points down the layers of docs/design.md ("Layout").

Layers, lowest first (a file may include files of its own layer and of the layers below):

  core       the math: core/ (the files cmake/core.cmake lists), include/augtask/
  lcmtypes   the message types (lcmtypes/, the generated <augtask_msgs/...>)
  transport  transport/
  sim        sim/
  config     config/
  analysis   analysis/
  processes  controller/, plant/, render/, tools/: one folder does not include
             another's files (only the layers below)
  outside    tests/, bench/, fuzz/, examples/, python/: may include anything; nothing above
             may include them

And one rule more (issue 14): the configuration holds the solver's plain data
(core/solver_params.h and the headers it needs), never the solver. Every core header that
config/ reaches, directly or through other core headers, must be one of CONFIG_CORE_HEADERS.

Every included project file must exist and every source file must sit in a layer: a new
folder fails the check until it is given one here.

usage: include_layers_test.py [--root DIR]   (exit 0: all arrows point down; 1: violations)
       include_layers_test.py --self-test    (breaks a small tree on purpose: must find each)
"""

import argparse
import os
import re
import sys
import tempfile

LAYER_ORDER = ["core", "lcmtypes", "transport", "sim", "config", "analysis", "processes",
               "outside"]
RANK = {name: i for i, name in enumerate(LAYER_ORDER)}
FOLDER_LAYER = {
    "core": "core",  # the math (cmake/core.cmake lists its files)
    "include": "core",
    "lcmtypes": "lcmtypes",
    "transport": "transport",
    "sim": "sim",
    "config": "config",
    "analysis": "analysis",
    "controller": "processes",
    "plant": "processes",
    "render": "processes",
    "tools": "processes",
    "tests": "outside",
    "bench": "outside",
    "fuzz": "outside",
    "examples": "outside",
    "python": "outside",
}
# The core headers the configuration may reach: plain data and the chain (joint names and limits
# that the scenario is checked against), not the solver or its parts.
CONFIG_CORE_HEADERS = {
    "core/notation.h",
    "core/schedule.h",
    "core/solver_params.h",
    "core/task.h",
    "core/reference.h",
    "core/kinematic_chain.h",
    "core/bounded_file.h",
    "core/urdf_shape.h",
}
SOURCE_EXTENSIONS = (".h", ".hpp", ".cc", ".cpp", ".inc")
SKIP_DIRS = {"models", "scenarios", "docs", "scripts", "cmake", "out"}
INCLUDE_RE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def core_files(root):
    """The core's sources and headers, as cmake/core.cmake lists them (core/NAME)."""
    text = open(os.path.join(root, "cmake", "core.cmake"), encoding="utf-8").read()
    names = re.findall(r"\$\{core_dir\}/([\w.]+\.(?:h|cc))", text)
    if not names:
        raise SystemExit(f"{root}/cmake/core.cmake: no ${{core_dir}}/FILE entries found")
    return {"core/" + n for n in names}


def source_files(root):
    for dirpath, dirnames, filenames in os.walk(root):
        rel_dir = os.path.relpath(dirpath, root)
        if rel_dir == ".":
            dirnames[:] = [d for d in dirnames
                           if not d.startswith((".", "build")) and d not in SKIP_DIRS]
        for f in filenames:
            if f.endswith(SOURCE_EXTENSIONS):
                yield os.path.normpath(os.path.join(rel_dir, f))


class Layers:
    def __init__(self, root):
        self.root = root
        self.core = core_files(root)

    def layer(self, path):
        """(layer, unit) of a file path relative to the root; unit: its top folder."""
        top = path.split(os.sep, 1)[0] if os.sep in path else ""
        if path in self.core:
            return "core", "core"
        return FOLDER_LAYER.get(top), top

    def resolve(self, including, bracket, name):
        """The included project file relative to the root, "lcmtypes" for a generated message
        type, or None for a header from outside the project (system, Eigen, MuJoCo, ...)."""
        if name.startswith("augtask_msgs/"):
            return "lcmtypes"
        if bracket == "<" and not name.startswith("augtask/"):
            return None
        for base in ("", "include", os.path.dirname(including)):
            candidate = os.path.normpath(os.path.join(base, name))
            if os.path.isfile(os.path.join(self.root, candidate)):
                return candidate
        if bracket == '"':
            return "missing"
        return None


def includes_of(root, path):
    with open(os.path.join(root, path), encoding="utf-8", errors="replace") as f:
        for number, line in enumerate(f, 1):
            m = INCLUDE_RE.match(line)
            if m:
                yield number, m.group(1), m.group(2)


def check(root):
    """Returns the list of violations, one line each ("FILE:LINE: ...")."""
    layers = Layers(root)
    problems = []
    edges = {}  # project file -> included project files (for the config rule)
    files = sorted(source_files(root))
    for path in files:
        layer, unit = layers.layer(path)
        if layer is None:
            problems.append(f"{path}: in no layer (give its folder one in "
                            f"tests/layout/include_layers_test.py and docs/design.md)")
            continue
        for number, bracket, name in includes_of(root, path):
            target = layers.resolve(path, bracket, name)
            if target is None:
                continue
            close = '"' if bracket == '"' else ">"
            where = f"{path}:{number}: #include {bracket}{name}{close}"
            if target == "missing":
                # Quoted includes that are not ours (e.g. a generated header) must be found too.
                problems.append(f"{where}: no such file in the tree")
                continue
            if target == "lcmtypes":
                t_layer, t_unit = "lcmtypes", "lcmtypes"
            else:
                edges.setdefault(path, set()).add(target)
                t_layer, t_unit = layers.layer(target)
                if t_layer is None:
                    problems.append(f"{where}: includes a file in no layer")
                    continue
            if RANK[t_layer] > RANK[layer]:
                problems.append(f"{where}: upward, from {layer} to {t_layer}")
            elif layer == "processes" and t_layer == "processes" and t_unit != unit:
                problems.append(f"{where}: sideways, from process {unit}/ to process {t_unit}/")
    # The configuration does not reach the solver, not even through another core header.
    for path in files:
        if layers.layer(path)[0] != "config":
            continue
        seen, stack = set(), [(t, [t]) for t in sorted(edges.get(path, ()))]
        while stack:
            target, chain = stack.pop()
            if target in seen or layers.layer(target)[0] != "core":
                continue
            seen.add(target)
            if target not in CONFIG_CORE_HEADERS:
                problems.append(f"{path}: reaches {target} (through {' -> '.join(chain)}): the "
                                f"configuration includes the core's data headers only "
                                f"({', '.join(sorted(CONFIG_CORE_HEADERS))})")
                continue
            stack.extend((t, chain + [t]) for t in sorted(edges.get(target, ())))
    return problems


def self_test():
    """A small tree with one violation of each kind; every one must be reported."""
    tree = {
        "cmake/core.cmake": "set(x ${core_dir}/solver.h ${core_dir}/task.h)\n",
        "core/solver.h": '#include "core/task.h"\n',
        "core/task.h": "#include <vector>\n",
        "controller/node.cc": '#include "core/solver.h"\n#include "config/scenario.h"\n',
        "config/scenario.h": '#include "core/task.h"\n',
        "config/bad.h": '#include "core/solver.h"\n',
        "config/sneaky.h": '#include "config/scenario.h"\n#include "core/reference.h"\n',
        "transport/bus.h": '#include "analysis/report.h"\n#include "augtask_msgs/m.hpp"\n',
        "analysis/report.h": '#include "config/scenario.h"\n#include "tests/helper.h"\n',
        "plant/node.cc": '#include "controller/node.h"\n',
        "controller/node.h": "\n",
        "tests/helper.h": '#include "plant/node.cc"\n',
        "strange/thing.cc": "\n",
        "sim/model.cc": '#include "sim/gone.h"\n',
    }
    tree["cmake/core.cmake"] = "set(x ${core_dir}/solver.h ${core_dir}/task.h ${core_dir}/reference.h)\n"
    tree["core/reference.h"] = '#include "core/solver.h"\n'
    expected = [
        "config/bad.h: reaches core/solver.h",
        "config/sneaky.h: reaches core/solver.h (through core/reference.h -> "
        "core/solver.h)",
        "transport/bus.h:1: #include \"analysis/report.h\": upward, from transport to analysis",
        "analysis/report.h:2: #include \"tests/helper.h\": upward, from analysis to outside",
        "plant/node.cc:1: #include \"controller/node.h\": sideways",
        "strange/thing.cc: in no layer",
        "sim/model.cc:1: #include \"sim/gone.h\": no such file",
    ]
    with tempfile.TemporaryDirectory() as root:
        for path, text in tree.items():
            os.makedirs(os.path.join(root, os.path.dirname(path)), exist_ok=True)
            with open(os.path.join(root, path), "w", encoding="utf-8") as f:
                f.write(text)
        problems = check(root)
    missed = [e for e in expected if not any(p.startswith(e) for p in problems)]
    extra = [p for p in problems if not any(p.startswith(e) for e in expected)]
    for p in problems:
        print("  found:", p)
    if missed or extra:
        for m in missed:
            print("self-test: NOT found:", m)
        for x in extra:
            print("self-test: reported although allowed:", x)
        return 1
    print(f"self-test: all {len(expected)} planted violations found, nothing else")
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--root", default=os.path.join(os.path.dirname(__file__), "..", ".."))
    parser.add_argument("--self-test", action="store_true")
    args = parser.parse_args()
    if args.self_test:
        return self_test()
    root = os.path.abspath(args.root)
    problems = check(root)
    for p in problems:
        print(p)
    if problems:
        print(f"include_layers: {len(problems)} include(s) against the layers "
              f"(docs/design.md, \"Layout\")")
        return 1
    print(f"include_layers: {sum(1 for _ in source_files(root))} files, every include points "
          f"down the layers")
    return 0


if __name__ == "__main__":
    sys.exit(main())
