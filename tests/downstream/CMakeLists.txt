# The installed core as a user's project finds it, and the Python module against the C++ tick.
# In the sanitizer build the module is instrumented: Debian's python3 is not, so the sanitizer
# runtimes are preloaded into it (CPython's own exit-time allocations are not leaks of ours).
set(python_env "")
if(AUGTASK_SANITIZE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE asan_rt OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so
                  OUTPUT_VARIABLE ubsan_rt OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(python_env "LD_PRELOAD=${asan_rt} ${ubsan_rt};ASAN_OPTIONS=detect_leaks=0")
endif()
# The install and a downstream Release build of its own: packaging, not repeated in the
# sanitizer build (docs/validation.md). 60 s on a quiet machine; the time-out is for a hang,
# not for a machine running other builds (it timed out at 300 s under a load of 11).
if(NOT AUGTASK_SANITIZE)
  add_test(NAME core_install_find_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/downstream_test.sh)
  set_tests_properties(core_install_find_package PROPERTIES
    ENVIRONMENT "AUGTASK_SOURCE_DIR=${CMAKE_SOURCE_DIR};AUGTASK_BUILD=${CMAKE_BINARY_DIR}"
    LABELS library TIMEOUT 900)
endif()
if(TARGET augtask_python)
  add_test(NAME python_solver_matches_cpp_tick
           COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/python/solver_test.py
                   ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
  set_tests_properties(python_solver_matches_cpp_tick PROPERTIES LABELS library TIMEOUT 120
                       ENVIRONMENT "${python_env}")
  # The scenario loader's feasibility checks reach Python (errors raise, warnings warn).
  add_test(NAME python_scenario_feasibility
           COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/python/scenario_feasibility_test.py
                   ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
  set_tests_properties(python_scenario_feasibility PROPERTIES LABELS library TIMEOUT 60
                       ENVIRONMENT "${python_env}")
endif()
add_test(NAME python_lcm_types_decode_the_wire
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/python/lcm_types_test.py
                 ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(python_lcm_types_decode_the_wire PROPERTIES LABELS library TIMEOUT 60
                     ENVIRONMENT "${python_env}")
# `pip install .` into fresh virtual environments with NumPy 2 and NumPy 1, offline (the wheels
# scripts/setup keeps in .deps/wheels), then examples/python/loop.py in each. A Release build of
# the module and what it links: not repeated in the sanitizer build.
if(NOT AUGTASK_SANITIZE)
  add_test(NAME python_pip_install_numpy1_and_numpy2
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/python/pip_install_test.sh)
  set_tests_properties(python_pip_install_numpy1_and_numpy2 PROPERTIES LABELS library
    TIMEOUT 1500 ENVIRONMENT "AUGTASK_SOURCE_DIR=${CMAKE_SOURCE_DIR};AUGTASK_LCM_PREFIX=${AUGTASK_LCM_PREFIX}")
endif()
