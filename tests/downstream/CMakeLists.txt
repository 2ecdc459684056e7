# The installed core as a user's project finds it, and the Python module against the C++ tick.
add_test(NAME core_install_find_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/downstream_test.sh)
set_tests_properties(core_install_find_package PROPERTIES
  ENVIRONMENT "AUGTASK_SOURCE_DIR=${CMAKE_SOURCE_DIR};AUGTASK_BUILD=${CMAKE_BINARY_DIR}"
  LABELS library TIMEOUT 300)
if(TARGET augtask_python)
  add_test(NAME python_solver_matches_cpp_tick
           COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/python/solver_test.py
                   ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
  set_tests_properties(python_solver_matches_cpp_tick PROPERTIES LABELS library TIMEOUT 120)
endif()
add_test(NAME python_lcm_types_decode_the_wire
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/python/lcm_types_test.py
                 ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(python_lcm_types_decode_the_wire PROPERTIES LABELS library TIMEOUT 60)
