include(GoogleTest)

# Malloc interposer shared by the allocation tests.
add_library(augtask_malloc_counter STATIC common/malloc_counter.cc)
target_include_directories(augtask_malloc_counter PUBLIC ${CMAKE_SOURCE_DIR})
if(NOT AUGTASK_SANITIZE)
  # LD_PRELOAD allocation trace of whole processes (tests/processes/rt_alloc_test.sh).
  add_library(augtask_alloc_trace SHARED common/alloc_trace.cc)
  target_include_directories(augtask_alloc_trace PRIVATE ${CMAKE_SOURCE_DIR})
endif()

function(augtask_test name)
  add_executable(${name} ${ARGN})
  if(AUGTASK_SANITIZE)
    # The test drivers under ASan alone; the code they test (the libraries) keeps UBSan too.
    # UBSan in gtest's and Eigen's templates was half of these files' compile
    # (sigma_estimator_test.cc: 42 s of CPU, 20 s without, 2026-12-20).
    target_compile_options(${name} PRIVATE -fno-sanitize=undefined)
  endif()
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE AUGTASK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

# tests/core/ mirrors core/: one test file per core file (tick_alloc_test and
# case_studies_test take the whole tick and the paper's runs).
augtask_test(kinematic_chain_test core/kinematic_chain_test.cc)
target_link_libraries(kinematic_chain_test PRIVATE augtask_core)
augtask_test(tool_frame_test core/tool_frame_test.cc)
target_link_libraries(tool_frame_test PRIVATE augtask_core)

# The bounded loader, the URDF pre-scan, the checked output file, the set-up checks.
foreach(t bounded_file urdf_shape output_file demand)
  augtask_test(${t}_test core/${t}_test.cc)
  target_link_libraries(${t}_test PRIVATE augtask_core)
endforeach()

augtask_test(wdls_test core/wdls_test.cc)
target_link_libraries(wdls_test PRIVATE augtask_core)

# The joint-centring objective and its ablation on the Panda (a scenario: the config layer).
augtask_test(joint_centring_test core/joint_centring_test.cc)
target_link_libraries(joint_centring_test PRIVATE augtask_ideal_run)

foreach(name schedule task solver_params augmented_task_solver)
  augtask_test(${name}_test core/${name}_test.cc)
  target_link_libraries(${name}_test PRIVATE augtask_core)
endforeach()

augtask_test(reference_test core/reference_test.cc)
target_link_libraries(reference_test PRIVATE augtask_core)
if(NOT AUGTASK_SANITIZE)  # the malloc interposer and ASan both replace malloc
  target_link_libraries(reference_test PRIVATE augtask_malloc_counter)
  target_compile_definitions(reference_test PRIVATE AUGTASK_MALLOC_COUNTER)
endif()

augtask_test(task_priority_test core/task_priority_test.cc)
target_link_libraries(task_priority_test PRIVATE augtask_core)

augtask_test(sigma_estimator_test core/sigma_estimator_test.cc)
target_link_libraries(sigma_estimator_test PRIVATE augtask_core)

# The joint limits on three published arms (.deps/robots, from scripts/setup).
augtask_test(step_limits_test core/step_limits_test.cc)
target_link_libraries(step_limits_test PRIVATE augtask_ideal_run)

augtask_test(case_studies_test core/case_studies_test.cc)
target_link_libraries(case_studies_test PRIVATE augtask_ideal_run)

# The mutation test and the allocation test run on one checked copy of the core, config, analysis,
# ideal run and reference stream (augtask_checked, below), not on the augtask_core that the
# processes link and users install. Not in the sanitizer build (docs/validation.md, "What the
# sanitizer pass runs"): every test of the core runs there, and the interposer and ASan both
# replace malloc.
if(NOT AUGTASK_SANITIZE)
# The checked copy, compiled once for both (an OBJECT library: its objects go into each binary
# whole, as its own sources did):
# - AUGTASK_SOLVER_FAULTS: the deliberate faults' branches (core/testing/solver_fault.h), off
#   unless a test sets one;
# - EIGEN_RUNTIME_NO_MALLOC with assertions on (-UNDEBUG): Eigen's guard is an eigen_assert, which
#   NDEBUG would compile out, so only this way does an Eigen heap allocation in a guarded tick
#   abort. Every TU of these binaries that uses Eigen agrees on both (PUBLIC).
add_library(augtask_checked OBJECT
            ${AUGTASK_CORE_SOURCES} ${CMAKE_SOURCE_DIR}/core/testing/solver_fault.cc
            ${AUGTASK_CONFIG_SOURCES} ${AUGTASK_ANALYSIS_SOURCES}
            ${CMAKE_SOURCE_DIR}/controller/ideal_run.cc ${CMAKE_SOURCE_DIR}/controller/reference_stream.cc)
target_include_directories(augtask_checked PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(augtask_checked PUBLIC AUGTASK_SOLVER_FAULTS EIGEN_RUNTIME_NO_MALLOC)
target_compile_options(augtask_checked PUBLIC -UNDEBUG)
target_link_libraries(augtask_checked PUBLIC augtask_transport augtask_iiwa_lcmtypes Eigen3::Eigen
                      ${urdfdom_LIBRARIES} yaml-cpp nlohmann_json::nlohmann_json)

augtask_test(paper_claims_mutation_test analysis/paper_claims_mutation_test.cc)
target_link_libraries(paper_claims_mutation_test PRIVATE augtask_checked)
set_tests_properties(${paper_claims_mutation_test_TESTS} PROPERTIES TIMEOUT 600)
endif()

augtask_test(scenario_test config/scenario_test.cc)
target_link_libraries(scenario_test PRIVATE augtask_config)
augtask_test(scenario_robot_keys_test config/scenario_robot_keys_test.cc)
target_link_libraries(scenario_robot_keys_test PRIVATE augtask_config)

augtask_test(scenario_driver_test config/scenario_driver_test.cc)
target_link_libraries(scenario_driver_test PRIVATE augtask_config)

augtask_test(yaml_hygiene_test config/yaml_hygiene_test.cc)
target_link_libraries(yaml_hygiene_test PRIVATE augtask_config)

augtask_test(scenario_solver_check_test config/scenario_solver_check_test.cc)
target_link_libraries(scenario_solver_check_test PRIVATE augtask_config)

augtask_test(scenario_feasibility_test config/scenario_feasibility_test.cc)
target_link_libraries(scenario_feasibility_test PRIVATE augtask_config)

augtask_test(reference_stream_test controller/reference_stream_test.cc)
target_link_libraries(reference_stream_test PRIVATE augtask_controller_node)
if(NOT AUGTASK_SANITIZE)  # the malloc interposer and ASan both replace malloc
  target_link_libraries(reference_stream_test PRIVATE augtask_malloc_counter)
  target_compile_definitions(reference_stream_test PRIVATE AUGTASK_MALLOC_COUNTER)
endif()

augtask_test(scenario_stream_bounds_test config/scenario_stream_bounds_test.cc)
target_link_libraries(scenario_stream_bounds_test PRIVATE augtask_analysis)

augtask_test(scenario_reference_test config/scenario_reference_test.cc)
target_link_libraries(scenario_reference_test PRIVATE augtask_config)

augtask_test(urdf_for_mujoco_test sim/urdf_for_mujoco_test.cc)
target_link_libraries(urdf_for_mujoco_test PRIVATE augtask_sim augtask_core)
augtask_test(mesh_and_package_test sim/mesh_and_package_test.cc)
target_link_libraries(mesh_and_package_test PRIVATE augtask_sim augtask_core)

augtask_test(event_log_test transport/event_log_test.cc)
target_link_libraries(event_log_test PRIVATE augtask_transport)
augtask_test(event_log_writer_test transport/event_log_writer_test.cc)
target_link_libraries(event_log_writer_test PRIVATE augtask_transport)

augtask_test(deadline_book_test transport/deadline_book_test.cc)
target_link_libraries(deadline_book_test PRIVATE augtask_transport)

augtask_test(loop_log_test transport/loop_log_test.cc)
target_link_libraries(loop_log_test PRIVATE augtask_transport)

augtask_test(lcm_bus_test transport/lcm_bus_test.cc)  # LCM ports 7906, 7907
target_link_libraries(lcm_bus_test PRIVATE augtask_transport)
augtask_test(udpm_receiver_test transport/udpm_receiver_test.cc)  # LCM ports 8220-8223
target_link_libraries(udpm_receiver_test PRIVATE augtask_transport)

augtask_test(message_auth_test transport/message_auth_test.cc)
target_link_libraries(message_auth_test PRIVATE augtask_transport augtask_config)

# One test file per transport file: the message checks, the summaries' JSON, process set-up,
# timing statistics, the stop signal and the loop publisher (over memq://, no network).
foreach(name messages rt_setup timing_stats stop_signal loop_publisher)
  augtask_test(${name}_test transport/${name}_test.cc)
  target_link_libraries(${name}_test PRIVATE augtask_transport)
endforeach()
augtask_test(json_line_test transport/json_line_test.cc)
target_link_libraries(json_line_test PRIVATE augtask_json_line)

augtask_test(seq_follower_test controller/seq_follower_test.cc)
target_link_libraries(seq_follower_test PRIVATE augtask_controller_node)

# The node classes' rules without LCM or real time; the malloc interposer checks their
# real-time entry points allocate nothing.
augtask_test(plant_node_test plant/plant_node_test.cc)
target_link_libraries(plant_node_test PRIVATE augtask_plant)
augtask_test(controller_node_test controller/controller_node_test.cc
             controller/controller_authority_test.cc)
target_link_libraries(controller_node_test PRIVATE augtask_controller_node)
if(NOT AUGTASK_SANITIZE)  # the malloc interposer and ASan both replace malloc
  foreach(node_test plant_node_test controller_node_test)
    target_link_libraries(${node_test} PRIVATE augtask_malloc_counter)
    target_compile_definitions(${node_test} PRIVATE AUGTASK_MALLOC_COUNTER)
  endforeach()
endif()

# augtask-offline refuses an infeasible scenario (exit 1) and warns of a doubtful one (no LCM).
add_test(NAME offline_feasibility_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/controller/offline_feasibility_test.sh)
set_tests_properties(offline_feasibility_test PROPERTIES LABELS unit TIMEOUT 60
  ENVIRONMENT "AUGTASK_SOURCE_DIR=${CMAKE_SOURCE_DIR};AUGTASK_BUILD=${CMAKE_BINARY_DIR}")

# controller/drivers/: the drake_iiwa adapter on the real node (LCM port 8261).
augtask_test(drake_iiwa_driver_test controller/drivers/drake_iiwa_driver_test.cc)
target_link_libraries(drake_iiwa_driver_test PRIVATE augtask_arm_drivers)
if(NOT AUGTASK_SANITIZE)  # the malloc interposer and ASan both replace malloc
  target_link_libraries(drake_iiwa_driver_test PRIVATE augtask_malloc_counter)
  target_compile_definitions(drake_iiwa_driver_test PRIVATE AUGTASK_MALLOC_COUNTER)
endif()

augtask_test(joint_servo_test plant/joint_servo_test.cc plant/computed_torque_test.cc
             plant/servo_gains_test.cc)
target_link_libraries(joint_servo_test PRIVATE augtask_plant)

augtask_test(command_limiter_test plant/command_limiter_test.cc)
target_link_libraries(command_limiter_test PRIVATE augtask_plant)

# The allocation test: the checked copy (Eigen's guard armed, above) and the malloc interposer.
if(NOT AUGTASK_SANITIZE)
augtask_test(tick_alloc_test core/tick_alloc_test.cc)
target_link_libraries(tick_alloc_test PRIVATE augtask_checked augtask_malloc_counter)
endif()
add_subdirectory(layout)
add_subdirectory(processes)
add_subdirectory(tools)
add_subdirectory(drivers)
add_subdirectory(render)
add_subdirectory(scripts)
add_subdirectory(faults)
add_subdirectory(two_hosts)
# Timing (the jitter suite) and the demo's page and figures (their processes are in the process
# and render tests): not in the sanitizer build (docs/validation.md).
if(NOT AUGTASK_SANITIZE)
  add_subdirectory(jitter)
  add_subdirectory(demo)
endif()
add_subdirectory(downstream)
