# Analysis layer, off the real-time path: the run record, LCM log to CSV, the paper's claims and
# the run analysis behind augtask-report (tools/).
set(AUGTASK_ANALYSIS_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/run_record.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/run_analysis.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/paper_claims.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/log_to_csv.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/log_to_csv_iiwa.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/scenario_bounds.cc
  CACHE INTERNAL "analysis sources")
add_library(augtask_analysis ${AUGTASK_ANALYSIS_SOURCES})
target_link_libraries(augtask_analysis PUBLIC augtask_config augtask_transport augtask_core
                      PRIVATE augtask_iiwa_lcmtypes)
