set(AUGTASK_COMMON_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/scenario.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/run_record.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/paper_claims.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/output_file.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/run_analysis.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/scenario_bounds.cc
  CACHE INTERNAL "common sources")

add_library(augtask_common ${AUGTASK_COMMON_SOURCES})
target_link_libraries(augtask_common PUBLIC augtask_core yaml-cpp)

# The scenario as JSON, for scripts (augtask-scenario); off the real-time path.
add_library(augtask_scenario_json scenario_json.cc)
target_link_libraries(augtask_scenario_json PUBLIC augtask_common PRIVATE nlohmann_json::nlohmann_json)

# LCM transport, message checks and timing statistics shared by plant, controller and render.
add_library(augtask_comm lcm_bus.cc messages.cc timing_stats.cc rt_setup.cc loop_log.cc
            message_auth.cc event_log.cc)
find_package(Threads REQUIRED)
target_link_libraries(augtask_comm PUBLIC augtask_lcmtypes lcm Threads::Threads PkgConfig::SODIUM)

# MuJoCo model loading shared by the plant and the renderer.
find_package(tinyxml2 REQUIRED)
add_library(augtask_mujoco ${CMAKE_CURRENT_SOURCE_DIR}/mujoco_model.cc
            ${CMAKE_CURRENT_SOURCE_DIR}/urdf_for_mujoco.cc)
target_link_libraries(augtask_mujoco PUBLIC mujoco::mujoco PRIVATE tinyxml2::tinyxml2)
target_include_directories(augtask_mujoco PUBLIC ${CMAKE_SOURCE_DIR})

add_library(augtask_log log_to_csv.cc)
target_link_libraries(augtask_log PUBLIC augtask_common augtask_comm)
add_executable(augtask-log2csv log2csv_main.cc)
target_link_libraries(augtask-log2csv PRIVATE augtask_log CLI11::CLI11)
add_executable(augtask-report report_main.cc)
target_link_libraries(augtask-report PRIVATE augtask_common CLI11::CLI11)
