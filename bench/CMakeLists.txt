# Benchmarks (not tests): see bench/tick_bench.cc for what each one measures.
# Orocos KDL is a comparison baseline only: it is linked into tick_bench and nowhere else.
find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)

add_executable(tick_bench tick_bench.cc)
target_link_libraries(tick_bench PRIVATE augtask_config augtask_transport benchmark::benchmark
                      ${orocos_kdl_LIBRARIES})
# KDL's and Google Benchmark's headers are not ours to keep warning-free.
target_include_directories(tick_bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_compile_definitions(tick_bench PRIVATE AUGTASK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# servo_bench: tracking error and lag of the plant's servos on a chirp and the case studies'
# commands (prints its figures; see bench/servo_bench.cc).
add_executable(servo_bench servo_bench.cc)
target_link_libraries(servo_bench PRIVATE augtask_plant augtask_ideal_run)
target_compile_definitions(servo_bench PRIVATE AUGTASK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
