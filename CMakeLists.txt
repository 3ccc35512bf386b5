cmake_minimum_required(VERSION 3.16)
project(swarm_formation_system LANGUAGES CXX C VERSION 0.1.0)

# Real-time multi-process quadrotor swarm with stress-matrix formation control.
# Layout: core/ (pure libraries: no LCM, no clock), lcmtypes/ (messages and the
# LCM bridge), simulator/, agents/, tools/, tests/, config/.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

option(SWARM_BUILD_TESTS "Build the test suite" ON)
option(SWARM_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(SWARM_PYTHON "Build the Python venv, message types and tools (python/; pip needs PyPI)" ON)

find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(octomap REQUIRED)
find_package(fcl REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

set(SWARM_BIN_DIR ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${SWARM_BIN_DIR})

# Pure cores first: nothing below core/ may link LCM.
add_subdirectory(core)
add_subdirectory(lcmtypes)
add_subdirectory(python)
add_subdirectory(simulator)
add_subdirectory(agents)
add_subdirectory(tools)

# The programs a run uses (tools/swarm-launch with --render, as
# `tools/quickstart run` flies): built first and alone by quickstart, so that
# the first flight does not wait for the tests and fuzz targets.
# swarm-launch brings the recorder (swarm-record) and the stock logger's
# queue shim with it (tools/launch).
add_custom_target(swarm-programs)
add_dependencies(swarm-programs swarm-launch swarm-sim swarm-agent swarm-report swarm-render)

if(SWARM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
