# Benchmarks (not tests): bench/README.md says what each one measures and how to read it.
# Orocos KDL is a comparison baseline only: it is linked into tick_bench and nowhere else.
find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)

# tick_bench: one Google Benchmark binary, one file per subject (bench/tick_bench.h); the
# figures and targets come from its JSON output through bench/summary.py.
add_executable(tick_bench
  tick_bench_main.cc
  tick_cases.cc
  tick_benchmarks.cc
  baseline_benchmarks.cc
  message_auth_benchmarks.cc
  experiment_benchmarks.cc)
target_link_libraries(tick_bench PRIVATE augtask_config augtask_transport benchmark::benchmark
                      ${orocos_kdl_LIBRARIES})
# KDL's and Google Benchmark's headers are not ours to keep warning-free.
target_include_directories(tick_bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_compile_definitions(tick_bench PRIVATE AUGTASK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The summary script on a hand-written JSON (unit tests), and on a short real run of tick_bench
# (every figure it reports is there: no benchmark renamed or lost).
add_test(NAME bench_summary_computes_targets
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/bench/bench_summary_test.py)
set_tests_properties(bench_summary_computes_targets PROPERTIES LABELS "bench;unit" TIMEOUT 60)
add_test(NAME bench_summary_reads_tick_bench
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/bench/tick_bench_summary_test.sh
                 $<TARGET_FILE:tick_bench>)
set_tests_properties(bench_summary_reads_tick_bench PROPERTIES
  ENVIRONMENT "AUGTASK_SOURCE_DIR=${CMAKE_SOURCE_DIR}" LABELS bench TIMEOUT 300)

# The mink comparison (bench/mink_compare): runs where its venv was made by hand, else skips.
if(TARGET augtask_python)
  add_test(NAME bench_mink_compare_runs
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/bench/mink_compare_test.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(bench_mink_compare_runs PROPERTIES
    ENVIRONMENT "AUGTASK_SOURCE_DIR=${CMAKE_SOURCE_DIR}" LABELS bench TIMEOUT 300
    SKIP_RETURN_CODE 77)
endif()

# servo_bench: tracking error and lag of the plant's servos on a chirp and the case studies'
# commands (prints its figures; see bench/servo_bench.cc).
add_executable(servo_bench servo_bench.cc)
target_link_libraries(servo_bench PRIVATE augtask_plant augtask_ideal_run)
target_compile_definitions(servo_bench PRIVATE AUGTASK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# receive_bench: the cost of one received datagram, the project's own receive path against
# LCM's (issue 24; docs/security.md). Real udpm on loopback, port 8228.
add_executable(receive_bench receive_bench.cc)
target_link_libraries(receive_bench PRIVATE augtask_transport benchmark::benchmark)
