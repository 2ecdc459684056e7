# Configuration layer: the scenario (loading, validation, its JSON dump) and the processes'
# shared flags. It includes the core's data headers only (core/solver_params.h, task.h,
# reference.h, kinematic_chain.h), never the solver (tests/layout checks it).
set(AUGTASK_CONFIG_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/scenario.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/scenario_bounds.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/scenario_driver.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/scenario_feasibility.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/scenario_modes.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/scenario_plant.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/scenario_reference.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/scenario_solver.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/scenario_stream.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/scenario_tasks.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/yaml_reader.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/yaml_hygiene.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/scenario_json.cc
  CACHE INTERNAL "configuration sources")
add_library(augtask_config ${AUGTASK_CONFIG_SOURCES})
# process_flags.h (header only) uses transport/rt_setup.h.
target_link_libraries(augtask_config PUBLIC augtask_core augtask_transport yaml-cpp
                      PRIVATE nlohmann_json::nlohmann_json)
# Position-independent: the Python module (python/) links it into a shared object.
set_target_properties(augtask_config PROPERTIES POSITION_INDEPENDENT_CODE ON)
