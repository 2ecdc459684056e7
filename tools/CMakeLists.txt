add_executable(augtask-inject inject_main.cc)
target_link_libraries(augtask-inject PRIVATE augtask_comm CLI11::CLI11)
add_executable(augtask-link link_main.cc)
target_link_libraries(augtask-link PRIVATE augtask_comm CLI11::CLI11)
