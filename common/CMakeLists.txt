set(AUGTASK_COMMON_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/scenario.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/run_record.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/paper_claims.cc
  CACHE INTERNAL "common sources")

add_library(augtask_common ${AUGTASK_COMMON_SOURCES})
target_link_libraries(augtask_common PUBLIC augtask_core yaml-cpp)
