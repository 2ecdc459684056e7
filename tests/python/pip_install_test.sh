#!/usr/bin/env bash
# `pip install .` as a Python user does it, offline, built once: in a fresh virtual environment
# with NumPy 2 (wheels from .deps/wheels, which scripts/setup fills from PyPI), `pip wheel
# --no-index --find-links .deps/wheels SOURCE` (what `pip install .` does first: scikit-build-core
# and pybind11 2.13 from that folder), then that wheel installed there and in a second fresh
# environment with NumPy 1 (the module does not depend on the NumPy it was built beside). In each:
# import augtask, examples/python/loop.py on the bundled planar arm, and loop.py on the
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
  if [ "$numpy" = 2.4.6 ]; then
    "${pip[@]}" wheel --quiet --no-deps --no-index --find-links "$wheels" -w "$work/dist" \
      --config-settings=build-dir="$work/cmake-build" --config-settings=cmake.define.AUGTASK_LCM_PREFIX="${AUGTASK_LCM_PREFIX:-$SRC/.deps/lcm-1.5.3}" \
      "$SRC" > "$work/wheel.log" 2>&1 || { tail -30 "$work/wheel.log"; fail "pip wheel ."; }
    echo "pip wheel . (NumPy $numpy beside it): $(( $(date +%s) - start )) s"
  fi
  wheel=$(ls "$work"/dist/augtask-*.whl) || fail "pip wheel left no augtask wheel in $work/dist"
  "${pip[@]}" install --quiet --no-index --find-links "$wheels" "$wheel" > "$work/pip-$numpy.log" 2>&1 ||
    { tail -30 "$work/pip-$numpy.log"; fail "pip install $(basename "$wheel") (NumPy $numpy)"; }
  echo "pip install $(basename "$wheel") with NumPy $numpy: ok"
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
