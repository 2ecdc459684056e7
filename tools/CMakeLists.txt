add_executable(augtask-inject inject_main.cc)
target_link_libraries(augtask-inject PRIVATE augtask_comm CLI11::CLI11)
add_executable(augtask-link link_main.cc)
target_link_libraries(augtask-link PRIVATE augtask_comm CLI11::CLI11)
add_executable(augtask-scenario scenario_main.cc)
target_link_libraries(augtask-scenario PRIVATE augtask_scenario_json CLI11::CLI11
                      nlohmann_json::nlohmann_json)
# Raw-UDP attacker for the hostile-input tests: plain sockets, deliberately not liblcm.
add_executable(augtask-attack attack_main.cc)
target_link_libraries(augtask-attack PRIVATE CLI11::CLI11)
