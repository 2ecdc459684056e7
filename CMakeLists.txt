cmake_minimum_required(VERSION 3.22)
project(augtask LANGUAGES C CXX)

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

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)
if(AUGTASK_STRICT)
  add_compile_options(-Werror)
endif()
if(AUGTASK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  # GCC 12 reports false -Wmaybe-uninitialized inside libstdc++ (std::function, std::regex)
  # when instrumenting; keep it out of -Werror for this build only.
  add_compile_options(-Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(mujoco REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
# Optional authentication of states and commands (common/message_auth.h): Debian's libsodium.
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)

# System headers for the dependencies: their own warnings are not ours to fix.
include_directories(SYSTEM ${urdfdom_INCLUDE_DIRS})
include_directories(${CMAKE_SOURCE_DIR})

enable_testing()

add_subdirectory(lcmtypes)
add_subdirectory(common)
add_subdirectory(controller)
add_subdirectory(plant)
add_subdirectory(render)
add_subdirectory(tools)
add_subdirectory(tests)
if(AUGTASK_BENCH)
  add_subdirectory(bench)
endif()
