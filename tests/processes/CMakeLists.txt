# Process tests: real augtask-plant and augtask-controller processes over real LCM. Each test
# has its own LCM port (URL) so that ctest -j2 never cross-talks. A test whose timing checks
# missed on a machine too noisy to hold its own baseline exits 77: skipped (timing.py).
function(augtask_process_test name script)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "AUGTASK_SOURCE_DIR=${CMAKE_SOURCE_DIR};AUGTASK_BUILD=${CMAKE_BINARY_DIR}"
    LABELS processes TIMEOUT 180 SKIP_RETURN_CODE 77)
endfunction()
augtask_process_test(lockstep_planar2_line lockstep_test.sh planar2_line 7711)
augtask_process_test(lockstep_puma7_artificial lockstep_test.sh puma7_artificial 7712)
augtask_process_test(lockstep_puma7_kinematic lockstep_test.sh puma7_kinematic 7713)
# Not in the sanitizer build (docs/validation.md, "What the sanitizer pass runs"): they rerun
# the processes of the lockstep tests above and compare outputs.
if(NOT AUGTASK_SANITIZE)
  augtask_process_test(lockstep_repeatable repeatable_test.sh 7714)
  augtask_process_test(lockstep_solver_variants variants_test.sh 8000)
  set_tests_properties(lockstep_solver_variants PROPERTIES TIMEOUT 300)
endif()
augtask_process_test(realtime_puma7_pd realtime_test.sh 7715)
augtask_process_test(watchdog_controller_killed watchdog_test.sh 7716)
augtask_process_test(two_runs_isolated isolation_test.sh 7717 7718)
augtask_process_test(bad_scenario_files bad_scenario_test.sh)
augtask_process_test(own_robot_published_urdf own_robot_test.sh 7796)
augtask_process_test(own_robot_six_and_seven_joint_tasks own_robot_arms_test.sh 8170)
# The Panda, UR5 and xArm7 as published (.deps/robots from scripts/setup), rendered, and the
# pair's exit by the bounds (tests/processes/published_arms_test.sh).
augtask_process_test(published_arms_as_shipped published_arms_test.sh 8280)
set_tests_properties(published_arms_as_shipped PROPERTIES TIMEOUT 600)
augtask_process_test(progress_line_says_the_last_second progress_line_test.sh 7945)
# The Panda and the iiwa14 on computed torque with the URDF's efforts: a triangle within the speed
# limits (from the plant's states), a sine to 1 mm / 1 mrad (computed_torque_limits_test.sh).
augtask_process_test(computed_torque_panda_within_limits computed_torque_limits_test.sh
                     computed_torque_panda_triangle 8314)
set_tests_properties(computed_torque_panda_within_limits PROPERTIES TIMEOUT 600)
# Not in the sanitizer build: the same processes and servo as the Panda's run there.
if(NOT AUGTASK_SANITIZE)
  # The computed-torque servo in the loop, efforts raised (lockstep_servo_test.sh).
  augtask_process_test(lockstep_servo_puma7_artificial lockstep_servo_test.sh puma7_artificial 7961)
  augtask_process_test(lockstep_servo_puma7_kinematic lockstep_servo_test.sh puma7_kinematic 7962)
  augtask_process_test(computed_torque_iiwa14_within_limits computed_torque_limits_test.sh
                       computed_torque_iiwa14_triangle 8340)
  set_tests_properties(computed_torque_iiwa14_within_limits PROPERTIES TIMEOUT 600)
endif()
augtask_process_test(signals_sigpipe_sigint signals_test.sh 7920)
# A live reference_t stream (examples/python/figure_eight.py) beside the realtime pair.
augtask_process_test(reference_stream_figure_eight reference_stream_test.sh 8110)
set_tests_properties(reference_stream_figure_eight PROPERTIES RUN_SERIAL TRUE)
# Generic scenario bounds through scripts/run and augtask-report: met (exit 0), exceeded (exit 4).
augtask_process_test(report_bounds_can_fail report_bounds_test.sh 8111)
set_tests_properties(realtime_puma7_pd watchdog_controller_killed PROPERTIES RUN_SERIAL TRUE)
# The timing verdict itself (timing.py): a loop made late on purpose is skipped against a fake
# noisy baseline and fails against a fake quiet one; neither may pass. Timing only: not in the
# sanitizer build.
if(NOT AUGTASK_SANITIZE)
add_test(NAME timing_verdict_skips_on_noisy_baseline
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/timing_verdict_test.sh skip 8114)
add_test(NAME timing_verdict_fails_on_late_loop
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/timing_verdict_test.sh fail 8115)
set_tests_properties(timing_verdict_skips_on_noisy_baseline timing_verdict_fails_on_late_loop
  PROPERTIES ENVIRONMENT "AUGTASK_SOURCE_DIR=${CMAKE_SOURCE_DIR};AUGTASK_BUILD=${CMAKE_BINARY_DIR}"
  LABELS processes TIMEOUT 120)
endif()
if(NOT AUGTASK_SANITIZE)  # ASan replaces malloc itself
  augtask_process_test(rt_loops_allocate_nothing rt_alloc_test.sh 7719)
  augtask_process_test(rt_loops_allocate_nothing_with_auth rt_alloc_test.sh 7946 auth)
  augtask_process_test(rt_loops_allocate_nothing_with_reference_stream rt_alloc_test.sh 8112 stream)
  augtask_process_test(rt_loops_allocate_nothing_with_signed_reference_stream rt_alloc_test.sh 8113
                       stream auth)
  # The same with the computed-torque servo (its limiter, substeps, warnings check).
  augtask_process_test(rt_loops_allocate_nothing_computed_torque rt_alloc_test.sh 7960
                       computed_torque)
  set_tests_properties(rt_loops_allocate_nothing rt_loops_allocate_nothing_with_auth
                       rt_loops_allocate_nothing_computed_torque
                       PROPERTIES RUN_SERIAL TRUE)
endif()
# The URDF read once per process (strace counts the opens).
augtask_process_test(urdf_parsed_once urdf_parsed_once_test.sh 8118)
# scripts/run never hangs: a plant that fails to load, and Ctrl-C, end it within 2 s.
augtask_process_test(run_fails_fast run_fails_fast_test.sh 8116)
