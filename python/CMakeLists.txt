# Python module `augtask`: the core solver with numpy in and out, and a scenario file's solver.
# pybind11 >= 2.12 (NumPy 2 support) from PyPI: the one scripts/setup puts in .deps/py for the
# build's module, or the build environment's under `pip install .` (scikit-build-core, SKBUILD).
# The build's module is for Debian's python3 (/usr/bin/python3), which the scripts and tests use.
if(EXISTS /usr/bin/python3 AND NOT DEFINED Python_EXECUTABLE AND NOT SKBUILD)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
if(SKBUILD)
  find_package(pybind11 2.12 CONFIG REQUIRED)
else()
  file(GLOB augtask_pybind11_dirs
       ${CMAKE_SOURCE_DIR}/.deps/py/lib/python3*/site-packages/pybind11/share/cmake/pybind11)
  find_package(pybind11 2.12 CONFIG QUIET PATHS ${augtask_pybind11_dirs} NO_DEFAULT_PATH)
  if(NOT pybind11_FOUND)
    message(STATUS "pybind11 >= 2.12 not found in .deps/py: no Python module (scripts/setup "
                   "installs pybind11 2.13.6 there)")
    return()
  endif()
endif()
pybind11_add_module(augtask_python augtask_module.cc)
set_target_properties(augtask_python PROPERTIES OUTPUT_NAME augtask
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(augtask_python PRIVATE augtask_core)
if(NOT AUGTASK_CORE_ONLY)
  # augtask.ScenarioSolver: a scenario file's solver and references, as the controller builds them.
  target_link_libraries(augtask_python PRIVATE augtask_config)
  target_compile_definitions(augtask_python PRIVATE AUGTASK_PYTHON_SCENARIO)
endif()
if(SKBUILD)
  # The wheel: the module at its root, nothing else.
  install(TARGETS augtask_python LIBRARY DESTINATION . COMPONENT python)
else()
  # A prefix install: into the site-packages of the Python it was built for, under the prefix
  # (e.g. PREFIX/lib/python3.11/site-packages; PYTHONPATH=that folder, or use `pip install .`).
  set(augtask_python_dir lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages)
  install(TARGETS augtask_python LIBRARY DESTINATION ${augtask_python_dir} COMPONENT python)
endif()
