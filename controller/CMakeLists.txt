# The controller's math (eq. 12 and friends) is a library; executables are thin.
set(AUGTASK_CORE_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/kinematic_chain.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/task.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/sigma_estimator.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/wdls.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/task_priority.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/reference.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/augmented_task_solver.cc
  CACHE INTERNAL "controller core sources")

add_library(augtask_core ${AUGTASK_CORE_SOURCES})
target_link_libraries(augtask_core PUBLIC Eigen3::Eigen ${urdfdom_LIBRARIES})

add_library(augtask_ideal_run ideal_run.cc)
target_link_libraries(augtask_ideal_run PUBLIC augtask_common)

add_executable(augtask-offline offline_main.cc)
target_link_libraries(augtask-offline PRIVATE augtask_ideal_run CLI11::CLI11)

add_library(augtask_controller_node controller_node.cc)
target_link_libraries(augtask_controller_node PUBLIC augtask_common augtask_comm)

add_executable(augtask-controller controller_main.cc)
target_link_libraries(augtask-controller PRIVATE augtask_controller_node CLI11::CLI11)
