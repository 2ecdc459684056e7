# Python module `augtask` (pybind11 from Debian): the core solver with numpy in and out.
# Built for Debian's python3 (/usr/bin/python3), which the scripts and tests use.
if(EXISTS /usr/bin/python3 AND NOT DEFINED Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "pybind11 not found: no Python module (apt-get install pybind11-dev python3-dev)")
  return()
endif()
pybind11_add_module(augtask_python augtask_module.cc)
set_target_properties(augtask_python PROPERTIES OUTPUT_NAME augtask
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(augtask_python PRIVATE augtask_core)
install(TARGETS augtask_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
