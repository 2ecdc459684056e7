# Fault tests: real processes over real LCM, each on its own port; they measure timing, so
# they run alone. Functional checks first; timing checks judged against the machine's own
# baseline (tests/processes/timing.py): 77, skipped, when a noisy machine made one miss.
function(augtask_fault_test name script)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "AUGTASK_SOURCE_DIR=${CMAKE_SOURCE_DIR};AUGTASK_BUILD=${CMAKE_BINARY_DIR}"
    LABELS faults TIMEOUT 240 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
endfunction()
augtask_fault_test(fault_garbage_on_every_channel garbage_test.sh 7741)
augtask_fault_test(fault_command_flood flood_test.sh 7742)
augtask_fault_test(fault_controller_killed_10_times controller_restarts_test.sh 7743)
augtask_fault_test(fault_plant_killed_and_restarted plant_restart_test.sh 7744)
augtask_fault_test(fault_bad_files bad_files_test.sh 7745)
augtask_fault_test(fault_disk_full_or_read_only resources_test.sh 7746)
augtask_fault_test(fault_process_stopped stall_test.sh 7747)
augtask_fault_test(fault_late_answers late_link_test.sh 7748 7749)
augtask_fault_test(fault_hostile_datagrams hostile_datagrams_test.sh 7900)
augtask_fault_test(fault_second_controller second_controller_test.sh 7942)
augtask_fault_test(fault_controllers_start_together controllers_start_together_test.sh 7948)
augtask_fault_test(fault_forged_seq_jumps forged_seq_test.sh 7943)
augtask_fault_test(fault_bad_tags_and_replays auth_test.sh 7944)
augtask_fault_test(fault_forged_controller_states forged_controller_states_test.sh 8225)
augtask_fault_test(fault_replayed_dead_run replayed_dead_run_test.sh 8226)
augtask_fault_test(fault_memory_bombs memory_bombs_test.sh 8227)
# Hostile files against every loader; outputs on a full disk and a controller without a plant.
augtask_fault_test(fault_hostile_files hostile_files_test.sh 8200)
augtask_fault_test(fault_lost_outputs lost_outputs_test.sh 8201)
# Forged log files against every reader of a log: no LCM, no timing, so not serial.
add_test(NAME fault_forged_logs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/forged_logs_test.sh)
set_tests_properties(fault_forged_logs PROPERTIES
  ENVIRONMENT "AUGTASK_SOURCE_DIR=${CMAKE_SOURCE_DIR};AUGTASK_BUILD=${CMAKE_BINARY_DIR}"
  LABELS faults TIMEOUT 120)
