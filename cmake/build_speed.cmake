# Build speed (docs/performance.md "Build time"): unity batches and precompiled
# third-party headers, both optional, and ccache configured so that precompiled headers still hit.
#   -DAERORESP_UNITY_BUILD=ON            the libraries' and the test binary's sources in batches
#   -DAERORESP_UNITY_BATCH_SIZE=N        sources per unity batch (default 6)
#   -DAERORESP_PRECOMPILED_HEADERS=ON    Eigen, nlohmann-json, httplib and GoogleTest precompiled
# Both are ON by default (a cold build's CPU time and the measurements: docs/performance.md,
# "Build time"); OFF compiles every source alone, as a build for a tool that reads one file would.
# Every target's sources must compile as one translation unit, whatever the batches are:
# scripts/check-unity-names checks that (CI runs it: scripts/test --all).
option(AERORESP_UNITY_BUILD "Compile the libraries' and the test binary's sources in unity batches" ON)
set(AERORESP_UNITY_BATCH_SIZE 6 CACHE STRING "Sources per unity batch (AERORESP_UNITY_BUILD)")
option(AERORESP_PRECOMPILED_HEADERS "Precompile the Eigen, nlohmann-json, httplib and GoogleTest headers" ON)

# ccache and precompiled headers (ccache manual, "Precompiled headers"): the sloppiness below, and
# CMake's -include of the precompiled header (GCC) or -include-pch with -fno-pch-timestamp (clang).
# Set on the launcher, so every way of configuring the tree (scripts/build, a bare cmake, the
# container build) hits the cache alike.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER
      ${CMAKE_COMMAND} -E env
      "CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime"
      ${CCACHE_PROGRAM})
endif()

# aeroresp_speed_up(TARGET [PCH header...]): the target's sources in unity batches and the given
# (third-party, never changing) headers precompiled once for the target.
function(aeroresp_speed_up target)
  cmake_parse_arguments(ARG "" "" "PCH" ${ARGN})
  if(AERORESP_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON
                          UNITY_BUILD_BATCH_SIZE ${AERORESP_UNITY_BATCH_SIZE})
  endif()
  if(AERORESP_PRECOMPILED_HEADERS AND ARG_PCH)
    target_precompile_headers(${target} PRIVATE ${ARG_PCH})
    if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      # Without it clang stamps the headers' mtimes into the PCH and ccache cannot reuse it.
      target_compile_options(${target} PRIVATE "SHELL:-Xclang -fno-pch-timestamp")
    endif()
  endif()
endfunction()
