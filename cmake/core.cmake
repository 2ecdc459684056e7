# augtask::core, the paper's math (chain from URDF, task, sigma estimator, schedules, WDLS, the
# tick). Needs only Eigen and urdfdom; installed with its headers (cmake/install.cmake).
set(core_dir ${CMAKE_SOURCE_DIR}/core)
set(AUGTASK_CORE_SOURCES
  ${core_dir}/kinematic_chain.cc
  ${core_dir}/task.cc
  ${core_dir}/sigma_estimator.cc
  ${core_dir}/schedule.cc
  ${core_dir}/wdls.cc
  ${core_dir}/step_limits.cc
  ${core_dir}/joint_centring.cc
  ${core_dir}/task_priority.cc
  ${core_dir}/reference.cc
  ${core_dir}/solver_params.cc
  ${core_dir}/augmented_task_solver.cc
  ${core_dir}/demand.cc
  ${core_dir}/bounded_file.cc
  ${core_dir}/urdf_shape.cc
  ${core_dir}/output_file.cc
  CACHE INTERNAL "core sources")
set(AUGTASK_CORE_HEADERS
  ${core_dir}/notation.h
  ${core_dir}/kinematic_chain.h
  ${core_dir}/task.h
  ${core_dir}/sigma_estimator.h
  ${core_dir}/schedule.h
  ${core_dir}/wdls.h
  ${core_dir}/step_limits.h
  ${core_dir}/joint_centring.h
  ${core_dir}/task_priority.h
  ${core_dir}/reference.h
  ${core_dir}/solver_params.h
  ${core_dir}/augmented_task_solver.h
  CACHE INTERNAL "core public headers")

add_library(augtask_core ${AUGTASK_CORE_SOURCES})
add_library(augtask::core ALIAS augtask_core)
set_target_properties(augtask_core PROPERTIES EXPORT_NAME core POSITION_INDEPENDENT_CODE ON)
# Installed layout: include/augtask/augtask.h (the one header users include) and the core's
# public headers under include/augtask/core/, included as <augtask/core/x.h>: only include/ is on
# a user's path, so no generic "core/" folder is. The core headers include each other by their
# sibling's name ("notation.h": found beside the including file, in the tree and installed
# alike); augtask.h includes "core/x.h", beside it when installed. Not installed: the sources,
# core/demand.h (the set-up checks) and core/testing/ (the mutation tests' faults).
target_include_directories(augtask_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(augtask_core PUBLIC Eigen3::Eigen PRIVATE urdfdom::urdfdom_model)
target_compile_features(augtask_core PUBLIC cxx_std_17)
