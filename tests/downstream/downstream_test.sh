#!/usr/bin/env bash
# augtask::core as a user gets it: configure the project with AUGTASK_CORE_ONLY=ON (no MuJoCo,
# LCM, OSMesa, yaml-cpp, CLI11 or GTest looked for), install it into a temporary prefix, build
# examples/ against it with find_package(augtask), and run the examples (C++ and Python).
set -euo pipefail
src=${AUGTASK_SOURCE_DIR:?}
build=${AUGTASK_BUILD:?}
tmp=$(mktemp -d /tmp/augtask-downstream.XXXXXX)
trap 'rm -rf "$tmp"' EXIT

echo "== core only: configure, build, install into $tmp/prefix"
cmake -S "$src" -B "$tmp/core" -G Ninja -DCMAKE_BUILD_TYPE=Release -DAUGTASK_CORE_ONLY=ON \
  -DAUGTASK_PYTHON=OFF -DCMAKE_INSTALL_PREFIX="$tmp/prefix" > "$tmp/core.log"
for pkg in mujoco lcm yaml-cpp CLI11 GTest; do
  if grep -q "^${pkg}_DIR:PATH=/" "$tmp/core/CMakeCache.txt"; then
    echo "FAIL: the core-only configure looked for $pkg"; exit 1
  fi
done
cmake --build "$tmp/core" -j 2 > "$tmp/build.log" || { cat "$tmp/build.log"; exit 1; }
cmake --install "$tmp/core" > /dev/null
test -f "$tmp/prefix/include/augtask/augtask.h"
test -f "$tmp/prefix/lib/cmake/augtask/augtaskConfig.cmake" || test -f "$tmp/prefix/lib/x86_64-linux-gnu/cmake/augtask/augtaskConfig.cmake"

echo "== the installed headers: under augtask/, each compiles alone with only include/ on the path"
# A user includes <augtask/...>; no generic core/ folder is put on their include path, and the
# mutation tests' faults and the core's internal checks are not installed.
targets=$(find "$tmp/prefix" -name augtaskTargets.cmake)
if grep -q 'include/augtask' "$targets"; then
  echo "FAIL: the exported target puts include/augtask on users' include path"; exit 1
fi
if grep -rq 'SolverFault\|AUGTASK_SOLVER_FAULT\|AUGTASK_DEMAND' "$tmp/prefix/include"; then
  echo "FAIL: a test seam or an internal macro is in the installed headers"; exit 1
fi
test ! -e "$tmp/prefix/include/augtask/core/testing"
for header in "$tmp"/prefix/include/augtask/augtask.h "$tmp"/prefix/include/augtask/core/*.h; do
  name=${header#"$tmp/prefix/include/"}
  echo "#include <$name>" | c++ -std=c++17 -fsyntax-only -x c++ -I"$tmp/prefix/include" \
    -isystem /usr/include/eigen3 - || { echo "FAIL: <$name> alone does not compile"; exit 1; }
done

echo "== examples/ with find_package(augtask)"
cmake -S "$src/examples" -B "$tmp/examples" -G Ninja -DCMAKE_PREFIX_PATH="$tmp/prefix" > "$tmp/ex.log" \
  || { cat "$tmp/ex.log"; exit 1; }
cmake --build "$tmp/examples" > "$tmp/exbuild.log" || { cat "$tmp/exbuild.log"; exit 1; }
"$tmp/examples/cpp_loop" "$src/examples/own_robot.urdf" 1
# Any arm: the published Panda (scripts/setup) by its links and a start; a tip that is not there
# is a message and exit 1, not an uncaught exception (exit 134).
"$tmp/examples/cpp_loop" \
  "$src/.deps/robots/share/example-robot-data/robots/panda_description/urdf/panda.urdf" 0.5 \
  panda_link0 panda_hand_tcp 0.3 -0.6 0.2 -2.2 0.1 1.7 0.8
rc=0
"$tmp/examples/cpp_loop" "$src/examples/own_robot.urdf" 1 base no_such_link 2> "$tmp/cpp_err.txt" || rc=$?
grep -q "cpp_loop: error: .*tip link 'no_such_link' not found" "$tmp/cpp_err.txt" && [ $rc -eq 1 ] ||
  { echo "FAIL: cpp_loop on a missing tip: exit $rc, $(cat "$tmp/cpp_err.txt")"; exit 1; }
"$tmp/examples/own_jacobian"

echo "== examples/python/loop.py with the module of this build"
if [ -d "$build/python" ] && ls "$build"/python/augtask*.so > /dev/null 2>&1; then
  PYTHONPATH="$build/python" /usr/bin/python3 "$src/examples/python/loop.py"
else
  echo "FAIL: no Python module in $build/python"; exit 1
fi
echo "downstream: OK"
