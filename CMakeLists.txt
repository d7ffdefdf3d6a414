cmake_minimum_required(VERSION 3.22)
# C is enabled because Cap'n Proto's CMake package needs it.
project(KnowTeam VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)

option(KNOWTEAM_WERROR "Treat warnings in KnowTeam's own code as errors" ON)
option(KNOWTEAM_BUILD_TESTS "Build the tests" ON)
option(KNOWTEAM_BUILD_BENCH "Build the benchmarks" ON)
option(KNOWTEAM_BUILD_APPS "Build the applications" ON)
option(KNOWTEAM_FUZZ "Build the libFuzzer targets (clang; the fuzz preset)" OFF)
set(KNOWTEAM_SANITIZE "" CACHE STRING "Sanitizers: empty, 'address;undefined' or 'thread'")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

include(KnowTeam)

# Every dependency is found here, once, so that imported targets are visible to all libraries.
find_package(Threads REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Clingo 5.4 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)  # configuration files (ConfigNode in libs/core)
find_package(SQLite3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(cppzmq REQUIRED)
find_package(CapnProto REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(httplib REQUIRED IMPORTED_TARGET cpp-httplib)
# OpenPGM, which ZeroMQ's epgm:// transport runs on: libs/net starts it once (PgmEnvironment.hpp).
pkg_check_modules(openpgm REQUIRED IMPORTED_TARGET openpgm-5.3)

if(KNOWTEAM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# Libraries in dependency order (DESIGN.md §1: arrows point down only).
foreach(lib core kb commonsense net engine solvers dialogue worldmodel agent)
  if(EXISTS ${CMAKE_SOURCE_DIR}/libs/${lib}/CMakeLists.txt)
    add_subdirectory(libs/${lib})
  endif()
endforeach()
# The example team's plugin (examples/teams/tidyup), for the agent tests and benchmarks.
add_subdirectory(examples/teams/tidyup/plugin)
if(KNOWTEAM_BUILD_APPS)
  add_subdirectory(apps/studio)
  add_subdirectory(apps/wumpus)
  add_subdirectory(apps/servicerobots)
  add_subdirectory(apps/knowteam)
endif()
if(KNOWTEAM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  find_package(Ceres REQUIRED)  # bench/csp_suite's baseline only
  add_subdirectory(bench)
endif()
