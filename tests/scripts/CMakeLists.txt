# Tests of the figure scripts (scripts/plot_*.py), run with Debian's /usr/bin/python3
# (matplotlib): bad input gives exit code 2 and a clear message; plot_all on an
# augtask-offline run of planar2_line writes the figures.
function(augtask_scripts_test name script)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "AUGTASK_SOURCE_DIR=${CMAKE_SOURCE_DIR};AUGTASK_BUILD=${CMAKE_BINARY_DIR}"
    LABELS scripts TIMEOUT 60)
endfunction()
if(NOT AUGTASK_SANITIZE)  # Python only: nothing of ours for the sanitizers to check
  augtask_scripts_test(plot_scripts_bad_input plot_bad_input_test.sh)
endif()
augtask_scripts_test(plot_all_planar2_line plot_all_test.sh)
augtask_scripts_test(scenario_json_loader scenario_json_test.sh)
