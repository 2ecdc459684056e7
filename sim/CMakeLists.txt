# Simulation layer: the MuJoCo model from a URDF (plant and renderer).
find_package(tinyxml2 REQUIRED)
add_library(augtask_sim mujoco_model.cc urdf_for_mujoco.cc)
target_link_libraries(augtask_sim PUBLIC mujoco::mujoco PRIVATE tinyxml2::tinyxml2)
target_include_directories(augtask_sim PUBLIC ${CMAKE_SOURCE_DIR})
