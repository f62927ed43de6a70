cmake_minimum_required(VERSION 3.25)
# The one place of the version: the CLI and server print it, api/openapi.yaml carries it
# (scripts/bundle-openapi), the .deb is named by it.
project(aeroresp VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# ccache, unity batches and precompiled headers (cmake/build_speed.cmake).
include(cmake/build_speed.cmake)

option(AERORESP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(AERORESP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(valijson REQUIRED)
# The service builds on these; found now so a missing package fails at configure time.
find_package(SQLite3 REQUIRED)
find_path(HTTPLIB_INCLUDE_DIR httplib.h REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)

add_subdirectory(core)
add_subdirectory(api)
add_subdirectory(server)
add_subdirectory(apps)
include(cmake/install.cmake)

if(AERORESP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(AERORESP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests/bench)
endif()
option(AERORESP_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; see scripts/fuzz)" OFF)
if(AERORESP_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_subdirectory(tests/fuzz)
endif()
