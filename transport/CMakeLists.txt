# Transport layer: the LCM bus, the messages and their checks, message tags, the loop publisher,
# RT set-up, the stop signal, the loop log, timing statistics, deadline counting and the LCM-log
# reader and writer. Below it: the generated message types only.
add_library(augtask_transport lcm_bus.cc udpm_receiver.cc messages.cc message_auth.cc rt_setup.cc loop_log.cc
            timing_stats.cc deadline_book.cc event_log.cc event_log_writer.cc stop_signal.cc
            loop_publisher.cc)
find_package(Threads REQUIRED)
target_link_libraries(augtask_transport PUBLIC augtask_core augtask_lcmtypes lcm Threads::Threads
                      PkgConfig::SODIUM)

# One-line JSON for the processes' summaries (nlohmann-json; off the real-time path).
add_library(augtask_json_line json_line.cc)
target_link_libraries(augtask_json_line PUBLIC nlohmann_json::nlohmann_json)
# Position-independent: the Python module links it (through augtask_config) into a shared object.
set_target_properties(augtask_transport PROPERTIES POSITION_INDEPENDENT_CODE ON)
