cmake_minimum_required(VERSION 3.22)
project(augtask VERSION 0.5.0 LANGUAGES C CXX)

# augtask: real-time redundancy resolution (augmented task space, weighted damped least-squares).
# One build; one target per folder. See ../shared/DESIGN.md (the contract) and README.md.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(AUGTASK_STRICT "Treat warnings as errors (CI sets this)" OFF)
option(AUGTASK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AUGTASK_BENCH "Build the benchmarks in bench/" ON)
# The core math (augtask::core) needs only Eigen and urdfdom. ON: build and install nothing else
# (no MuJoCo, LCM, OSMesa, yaml-cpp, CLI11 or GTest is looked for).
option(AUGTASK_CORE_ONLY "Build only the installable core library (Eigen + urdfdom)" OFF)
option(AUGTASK_PYTHON "Build the Python module (pybind11), if pybind11 is found" ON)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)
if(AUGTASK_STRICT)
  add_compile_options(-Werror)
endif()
if(AUGTASK_SANITIZE)
  # UBSan without its null and alignment checks: in Eigen's templates those two are a third of
  # the instrumented compile (sigma_estimator_test.cc: 42 s of CPU with them, 29 s without,
  # 2026-12-20), and a null dereference still faults and is reported by ASan. The fuzzers
  # (scripts/fuzz) keep the whole UBSan set on the message and log decoders, where a misaligned
  # read of a datagram could hide.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=alignment,null
                      -fno-omit-frame-pointer -fno-sanitize-recover=all)
  # GCC 12 reports false -Wmaybe-uninitialized inside libstdc++ (std::function, std::regex)
  # when instrumenting; keep it out of -Werror for this build only.
  add_compile_options(-Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=alignment,null)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)

# System headers for the dependencies: their own warnings are not ours to fix.
include_directories(SYSTEM ${urdfdom_INCLUDE_DIRS})

include(cmake/core.cmake)
include(cmake/install.cmake)
if(AUGTASK_PYTHON)
  add_subdirectory(python)
endif()
if(AUGTASK_CORE_ONLY)
  return()
endif()

find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(mujoco REQUIRED)
find_package(PkgConfig REQUIRED)
# Optional authentication of states and commands (transport/message_auth.h): Debian's libsodium.
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
# LCM 1.5.3 from the project-local prefix that scripts/setup unpacks (the PyPI wheel), never
# Debian's liblcm 1.3.1 (its fragment reassembly writes out of bounds on hostile datagrams:
# docs/security.md). Binaries find liblcm.so by their build RPATH.
set(AUGTASK_LCM_PREFIX ${CMAKE_SOURCE_DIR}/.deps/lcm-1.5.3
    CACHE PATH "Prefix of LCM 1.5.3 (scripts/setup installs it there)")
find_package(lcm 1.5.3 EXACT CONFIG PATHS ${AUGTASK_LCM_PREFIX} NO_DEFAULT_PATH)
if(NOT lcm_FOUND)
  message(FATAL_ERROR "LCM 1.5.3 not found in AUGTASK_LCM_PREFIX=${AUGTASK_LCM_PREFIX}: run "
                      "scripts/setup (it unpacks the pinned lcm==1.5.3 wheel there)")
endif()
# Scripts and tests run LCM's tools (lcm-logger, lcm-spy) from <build>/lcm/bin.
file(CREATE_LINK ${AUGTASK_LCM_PREFIX} ${CMAKE_BINARY_DIR}/lcm SYMBOLIC)

include_directories(${CMAKE_SOURCE_DIR})

enable_testing()

# Layers, lowest first (docs/design.md "Layout"; tests/layout/ checks the includes): the core
# (cmake/core.cmake, above), the message types, transport, simulation, configuration, analysis,
# then the processes and tools.
add_subdirectory(lcmtypes)
add_subdirectory(transport)
add_subdirectory(sim)
add_subdirectory(config)
add_subdirectory(analysis)
add_subdirectory(controller)
add_subdirectory(plant)
add_subdirectory(render)
add_subdirectory(tools)
add_subdirectory(tests)
if(AUGTASK_BENCH)
  add_subdirectory(bench)
endif()
