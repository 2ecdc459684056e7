# Drake's simulated iiwa14 under the controller (driver drake_iiwa, docs/real-arm.md): pydrake
# from .deps/drake (scripts/setup). LCM port 8262. Functional checks in lockstep; the real-time
# part's timing figures through TimingChecks (exit 77: skipped on a noisy machine).
# It runs the controller under the allocation trace (LD_PRELOAD), which the sanitizer build
# does not have (ASan replaces malloc itself): normal build only, as rt_loops_allocate_nothing.
if(NOT AUGTASK_SANITIZE)
add_test(NAME drake_iiwa_circle COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/drake_iiwa_test.sh 8262)
set_tests_properties(drake_iiwa_circle PROPERTIES
  ENVIRONMENT "AUGTASK_SOURCE_DIR=${CMAKE_SOURCE_DIR};AUGTASK_BUILD=${CMAKE_BINARY_DIR}"
  LABELS processes TIMEOUT 180 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endif()
