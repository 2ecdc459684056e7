add_executable(augtask-inject inject_main.cc)
target_link_libraries(augtask-inject PRIVATE augtask_transport CLI11::CLI11)
add_executable(augtask-link link_main.cc)
target_link_libraries(augtask-link PRIVATE augtask_transport CLI11::CLI11)
add_executable(augtask-scenario scenario_main.cc)
target_link_libraries(augtask-scenario PRIVATE augtask_config CLI11::CLI11
                      nlohmann_json::nlohmann_json)
# Raw-UDP attacker for the hostile-datagram tests: plain sockets, deliberately not liblcm.
add_executable(augtask-attack attack_main.cc attack_states.cc)
target_link_libraries(augtask-attack PRIVATE CLI11::CLI11 augtask_transport)  # stop_signal
# The run's logger: LCM log in lcm-logger's format through the own receive path (scripts/run).
add_executable(augtask-logger logger_main.cc logger.cc)
target_link_libraries(augtask-logger PRIVATE augtask_transport augtask_config CLI11::CLI11)
# Offline: LCM log to CSV, and the report (paper claims and analysis) of a run.
add_executable(augtask-log2csv log2csv_main.cc)
target_link_libraries(augtask-log2csv PRIVATE augtask_analysis CLI11::CLI11)
add_executable(augtask-report report_main.cc)
target_link_libraries(augtask-report PRIVATE augtask_analysis CLI11::CLI11)
# The pair's 1 kHz structure without its work (scripts/jitter's pingpong case): always built,
# the sanitizer build too (bench/ is off there).
add_executable(augtask-pingpong pingpong_main.cc pingpong.cc)
target_link_libraries(augtask-pingpong PRIVATE augtask_transport augtask_json_line augtask_config
                      CLI11::CLI11)
