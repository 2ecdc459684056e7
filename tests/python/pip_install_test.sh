#!/usr/bin/env bash
# `pip install .` as a Python user does it, offline: two fresh virtual environments, one with
# NumPy 2 and one with NumPy 1 (wheels from .deps/wheels, which scripts/setup fills from PyPI),
# each `pip install --no-index --find-links .deps/wheels SOURCE` (scikit-build-core and pybind11
# 2.13 from that folder; the CMake build folder shared, so the second install reuses it), then in
# each: import augtask, examples/python/loop.py on the bundled planar arm, and loop.py on the
# seven-joint worked example through its scenario file (augtask.ScenarioSolver).
# usage: pip_install_test.sh   (AUGTASK_SOURCE_DIR set)
set -euo pipefail
SRC=${AUGTASK_SOURCE_DIR:?}
work=$(mktemp -d /tmp/augtask-pip.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
wheels=$SRC/.deps/wheels
[ -d "$wheels" ] || fail "$wheels missing: scripts/setup makes it"
for numpy in 2.4.6 1.26.4; do
  env=$work/numpy-$numpy
  /usr/bin/python3 -m venv "$env"
  pip=("$env/bin/python" -m pip --disable-pip-version-check --no-cache-dir)
  "${pip[@]}" install --quiet --no-index --find-links "$wheels" "numpy==$numpy"
  start=$(date +%s)
  "${pip[@]}" install --quiet --no-index --find-links "$wheels" \
    --config-settings=build-dir="$work/cmake-build" \
    --config-settings=cmake.define.AUGTASK_LCM_PREFIX="${AUGTASK_LCM_PREFIX:-$SRC/.deps/lcm-1.5.3}" \
    "$SRC" > "$work/pip-$numpy.log" 2>&1 || { tail -30 "$work/pip-$numpy.log"; fail "pip install . (NumPy $numpy)"; }
  echo "pip install . with NumPy $numpy: $(( $(date +%s) - start )) s"
  cd "$work"  # not the source folder: the installed module, not a build's
  "$env/bin/python" -c "import augtask, numpy; print('import augtask: ok, numpy', numpy.__version__, 'from', augtask.__file__)"
  "$env/bin/python" -c "import numpy, sys; sys.exit(0 if numpy.__version__ == '$numpy' else 1)" ||
    fail "the environment's NumPy is not $numpy"
  "$env/bin/python" "$SRC/examples/python/loop.py" || fail "loop.py with NumPy $numpy"
  "$env/bin/python" "$SRC/examples/python/loop.py" --scenario "$SRC/examples/own_robot/arm7_circle.yaml" ||
    fail "loop.py --scenario with NumPy $numpy"
  cd - > /dev/null
done
echo "pip_install: ok"
