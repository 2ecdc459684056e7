# Render process: OSMesa off-screen context, MuJoCo scene, PNG frames, ffmpeg video, the binary.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)

add_library(augtask_render
  osmesa_context.cc
  scene_renderer.cc
  mujoco_builtins.cc
  overlay_painter.cc
  png_writer.cc
  video_writer.cc
  frame_output.cc
  render_messages.cc
  offline_plan.cc
  parallel_render.cc
  log_scan.cc
  render_run.cc)
target_link_libraries(augtask_render PUBLIC
  augtask_config augtask_transport augtask_sim augtask_lcmtypes PkgConfig::OSMESA PkgConfig::LIBPNG
  PRIVATE augtask_iiwa_lcmtypes)

add_executable(augtask-render render_main.cc)
target_link_libraries(augtask-render PRIVATE augtask_render CLI11::CLI11)

if(AUGTASK_BENCH)  # a benchmark (docs/validation.md), built with the others
  add_executable(augtask-render-bench render_bench_main.cc)
  target_link_libraries(augtask-render-bench PRIVATE augtask_render CLI11::CLI11)
endif()
