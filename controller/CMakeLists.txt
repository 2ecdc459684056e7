# The controller's math (eq. 12 and friends) is the library augtask_core (cmake/core.cmake,
# built first by the top level); the controller process and tools are thin executables.

add_library(augtask_ideal_run ideal_run.cc)
target_link_libraries(augtask_ideal_run PUBLIC augtask_analysis)

add_executable(augtask-offline offline_main.cc)
target_link_libraries(augtask-offline PRIVATE augtask_ideal_run CLI11::CLI11)

add_library(augtask_controller_node controller_node.cc seq_follower.cc reference_stream.cc)
target_link_libraries(augtask_controller_node PUBLIC augtask_analysis augtask_transport
                      PRIVATE augtask_json_line)

# The process: the node on LCM and CLOCK_MONOTONIC.
add_library(augtask_controller_process controller_process.cc)
target_link_libraries(augtask_controller_process PUBLIC augtask_controller_node
                      augtask_arm_drivers)

# The arms the controller drives (the scenario's driver, docs/real-arm.md): one adapter each.
add_library(augtask_arm_drivers drivers/arm_driver.cc drivers/augtask_driver.cc
            drivers/drake_iiwa_driver.cc)
target_link_libraries(augtask_arm_drivers PUBLIC augtask_controller_node augtask_iiwa_lcmtypes
                      PRIVATE nlohmann_json::nlohmann_json)

add_executable(augtask-controller controller_main.cc)
target_link_libraries(augtask-controller PRIVATE augtask_controller_process CLI11::CLI11)
