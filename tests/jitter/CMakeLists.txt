# Timing-jitter suite (scripts/jitter): a smoke run of the whole suite, and unit tests of the
# report's histogram and percentile code. The smoke run measures timing: RUN_SERIAL, and its
# own LCM ports (7830 for the loop, 7831 for the loaded case, 7832 for the ping-pong).
set(AUGTASK_JITTER_ENV "AUGTASK_SOURCE_DIR=${CMAKE_SOURCE_DIR};AUGTASK_BUILD=${CMAKE_BINARY_DIR};AUGTASK_SANITIZE=${AUGTASK_SANITIZE}")
add_test(NAME jitter_smoke COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/jitter_smoke_test.sh 7830)
set_tests_properties(jitter_smoke PROPERTIES
  ENVIRONMENT "${AUGTASK_JITTER_ENV}" LABELS jitter RUN_SERIAL TRUE TIMEOUT 120
  SKIP_RETURN_CODE 77)
add_test(NAME jitter_report_histograms
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/jitter_report_test.py)
set_tests_properties(jitter_report_histograms PROPERTIES
  ENVIRONMENT "${AUGTASK_JITTER_ENV}" LABELS jitter TIMEOUT 60)
