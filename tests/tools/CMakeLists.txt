# tools/: augtask-logger over real LCM (its own port), LCM's Python module from <build>/lcm.
add_test(NAME tools_logger COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/logger_test.sh 8300)
set_tests_properties(tools_logger PROPERTIES
  ENVIRONMENT "AUGTASK_SOURCE_DIR=${CMAKE_SOURCE_DIR};AUGTASK_BUILD=${CMAKE_BINARY_DIR}"
  LABELS processes TIMEOUT 120)
