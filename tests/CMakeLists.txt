# One GoogleTest binary for the whole tree (quick to link on 2 cores); tests/ mirrors the source tree.
file(GLOB_RECURSE AERORESP_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/api/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/regression/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
file(GLOB_RECURSE AERORESP_SERVER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/server/*.cpp)
list(APPEND AERORESP_TEST_SOURCES ${AERORESP_SERVER_TEST_SOURCES})
add_executable(aeroresp_tests ${AERORESP_TEST_SOURCES})
aeroresp_speed_up(aeroresp_tests PCH <gtest/gtest.h> <nlohmann/json.hpp> <Eigen/Dense>
                  <httplib.h> <cmath> <map> <string> <vector>)
target_link_libraries(aeroresp_tests PRIVATE aeroresp_api GTest::gtest_main GTest::gmock)
# The tests' own code is set-up and assertions around calls into the libraries, which keep the
# configuration's optimization (-O3 in Release): -O1 compiles it in about half the time and runs
# the suite as fast (docs/performance.md, "Build time"). -O level never changes an IEEE result
# here (no -ffast-math, no FMA on the x86-64 baseline), so what the libraries compute is the same.
set(AERORESP_TEST_OPTIMIZATION "-O1" CACHE STRING "Optimization of the test binary's own code in optimized builds ('' keeps the configuration's)")
if(AERORESP_TEST_OPTIMIZATION AND CMAKE_BUILD_TYPE MATCHES "^(Release|MinSizeRel)$")
  target_compile_options(aeroresp_tests PRIVATE ${AERORESP_TEST_OPTIMIZATION})
endif()
# GoogleTest's macros put __FILE__ into every test. A unity batch includes its sources by absolute
# path, so without this map each checkout's batches would differ and miss the shared ccache.
if(AERORESP_UNITY_BUILD)
  target_compile_options(aeroresp_tests PRIVATE -fmacro-prefix-map=${PROJECT_SOURCE_DIR}/=)
endif()
target_link_libraries(aeroresp_tests PRIVATE aeroresp_server)
add_dependencies(aeroresp_tests aeroresp-server)
# The checkout's paths only in the files that use them: every other test file then compiles to
# the same ccache entry in any clone or worktree.
set_source_files_properties(
  ${CMAKE_CURRENT_SOURCE_DIR}/api/cli_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/api/jobs/job_kinds_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/regression/regression_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/server/user_docs_test.cpp
  PROPERTIES COMPILE_DEFINITIONS
  "AERORESP_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";AERORESP_CLI_PATH=\"$<TARGET_FILE:aeroresp>\"")
set_source_files_properties(
  ${CMAKE_CURRENT_SOURCE_DIR}/server/http/server_options_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/server/http/openapi_document_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/server/worker/worker_pool_test.cpp
  PROPERTIES COMPILE_DEFINITIONS
  "AERORESP_SERVER_PATH=\"$<TARGET_FILE:aeroresp-server>\";AERORESP_CLI_PATH=\"$<TARGET_FILE:aeroresp>\"")
add_dependencies(aeroresp_tests aeroresp)
include(GoogleTest)
# Tests whose name contains "Slow" are labelled slow; `ctest -LE slow` skips them.
gtest_discover_tests(aeroresp_tests
  TEST_FILTER "-*Slow*"
  DISCOVERY_TIMEOUT 60)
gtest_discover_tests(aeroresp_tests
  TEST_FILTER "*Slow*"
  TEST_SUFFIX ".slow"
  PROPERTIES LABELS slow
  DISCOVERY_TIMEOUT 60)
# api/openapi.yaml's bundled schemas and info.version are generated from schemas/ and the project
# version (scripts/bundle-openapi); a stale file fails here.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME openapi_bundle_is_current
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/bundle-openapi --check)
  # The committed uPlot in dashboard/vendor/ is the version dashboard/package(-lock).json pin, and
  # byte for byte npm's when dashboard/node_modules is installed (scripts/vendor-dashboard).
  # docs/physics/turbulence.md's result tables are the CLI's results (scripts/turbulence-doc-tables).
  add_test(NAME docs_turbulence_tables_are_current
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/turbulence-doc-tables --check
                   --cli $<TARGET_FILE:aeroresp>)
  # The kind enum of schemas/job.schema.json and the kinds of tests/fuzz/job.dict are the
  # registry's, as the CLI lists it (scripts/generate-kind-lists).
  add_test(NAME kind_lists_are_current
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/generate-kind-lists --check
                   --cli $<TARGET_FILE:aeroresp>)
  add_test(NAME dashboard_vendored_uplot_is_current
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/vendor-dashboard --check)
endif()
# The server-side tests again against PostgreSQL: AERORESP_TEST_STORE=postgresql makes
# their fixtures open a fresh schema of the cluster at AERORESP_TEST_PG_URL (scripts/test starts
# one with scripts/pg-test-cluster); without it they skip.
gtest_discover_tests(aeroresp_tests
  TEST_FILTER "JobStoreTest.*:HttpServiceTest.*:HttpFeaturesTest.*:HttpExportsTest.*-*Slow*"
  TEST_PREFIX "postgresql."
  PROPERTIES ENVIRONMENT "AERORESP_TEST_STORE=postgresql" LABELS postgresql
  DISCOVERY_TIMEOUT 60)
