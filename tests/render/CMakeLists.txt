# Render tests. Each test that uses LCM's network has its own LCM URL (port), so ctest -j works.
add_library(augtask_render_test_log STATIC test_log.cc)
target_link_libraries(augtask_render_test_log PUBLIC augtask_analysis augtask_lcmtypes)

add_executable(augtask-render-test-log make_test_log_main.cc)
target_link_libraries(augtask-render-test-log PRIVATE augtask_render_test_log CLI11::CLI11)

augtask_test(render_test scene_renderer_test.cc render_run_test.cc batched_draw_test.cc)
target_link_libraries(render_test PRIVATE augtask_render augtask_render_test_log)
target_compile_definitions(render_test PRIVATE
  AUGTASK_RENDER_BIN="$<TARGET_FILE:augtask-render>"
  AUGTASK_LOG2CSV_BIN="$<TARGET_FILE:augtask-log2csv>")
add_dependencies(render_test augtask-render augtask-log2csv)
