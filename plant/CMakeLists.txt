add_library(augtask_plant command_limiter.cc joint_servo.cc plant_node.cc servo_gains.cc)
target_link_libraries(augtask_plant PUBLIC augtask_config augtask_transport augtask_sim)

add_executable(augtask-plant plant_main.cc)
target_link_libraries(augtask-plant PRIVATE augtask_plant CLI11::CLI11)
