# The examples are a project of their own, as a user's would be: they find augtask::core
# installed (find_package(augtask)); tests/downstream/ installs the core into a temporary
# prefix and builds and runs them.
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<install prefix> && cmake --build build-examples
cmake_minimum_required(VERSION 3.22)
project(augtask_examples LANGUAGES CXX)
find_package(augtask 0.5 REQUIRED)
add_executable(cpp_loop cpp_loop/main.cc)
target_link_libraries(cpp_loop PRIVATE augtask::core)
add_executable(own_jacobian own_jacobian/main.cc)
target_link_libraries(own_jacobian PRIVATE augtask::core)
