add_library(augtask_plant command_limiter.cc joint_servo.cc plant_node.cc servo_gains.cc)
target_link_libraries(augtask_plant PUBLIC augtask_config augtask_transport augtask_sim
                      PRIVATE augtask_json_line)

# The process: the node on LCM and CLOCK_MONOTONIC.
add_library(augtask_plant_process plant_process.cc)
target_link_libraries(augtask_plant_process PUBLIC augtask_plant)

add_executable(augtask-plant plant_main.cc)
target_link_libraries(augtask-plant PRIVATE augtask_plant_process CLI11::CLI11)
