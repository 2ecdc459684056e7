# Simulation layer: the MuJoCo model from a URDF (plant and renderer).
find_package(tinyxml2 REQUIRED)
find_package(assimp REQUIRED)
add_library(augtask_sim mujoco_model.cc urdf_for_mujoco.cc package_path.cc mesh_convert.cc)
target_link_libraries(augtask_sim PUBLIC mujoco::mujoco PRIVATE tinyxml2::tinyxml2 assimp::assimp)
target_include_directories(augtask_sim PUBLIC ${CMAKE_SOURCE_DIR})
