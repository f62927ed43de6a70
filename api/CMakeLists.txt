# api/: job JSON <-> core calls: jobs/ (the kind registry, one folder per kind), inputs/ (readers),
# validation/ (schemas, problems), outputs/ (CSV, plots, JSON), process/ (what both programs set up).
file(GLOB_RECURSE AERORESP_EMBEDDED CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}
     ${PROJECT_SOURCE_DIR}/schemas/*.json
     ${PROJECT_SOURCE_DIR}/api/catalog/*.json
     ${PROJECT_SOURCE_DIR}/api/examples/*.json
     ${PROJECT_SOURCE_DIR}/dashboard/*
     ${PROJECT_SOURCE_DIR}/api/openapi.yaml)
# dashboard/package*.json and node_modules/ are npm's (scripts/vendor-dashboard); the page uses the
# committed copy in dashboard/vendor/, so a checkout without npm embeds the same files.
list(FILTER AERORESP_EMBEDDED EXCLUDE REGEX "^dashboard/(node_modules/|package(-lock)?\\.json$)")
set(AERORESP_EMBEDDED_ABS "")
foreach(f ${AERORESP_EMBEDDED})
  list(APPEND AERORESP_EMBEDDED_ABS ${PROJECT_SOURCE_DIR}/${f})
endforeach()
string(REPLACE ";" "|" AERORESP_EMBEDDED_ARG "${AERORESP_EMBEDDED}")
set(EMBED_OUT ${CMAKE_CURRENT_BINARY_DIR}/embedded_resources.cpp)
add_custom_command(
  OUTPUT ${EMBED_OUT}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${EMBED_OUT} -DROOT=${PROJECT_SOURCE_DIR}
          "-DFILES=${AERORESP_EMBEDDED_ARG}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_resources.cmake
  DEPENDS ${AERORESP_EMBEDDED_ABS} ${PROJECT_SOURCE_DIR}/cmake/embed_resources.cmake
  COMMENT "Embedding schemas, catalog and examples"
  VERBATIM)

file(GLOB_RECURSE AERORESP_API_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(aeroresp_api STATIC ${AERORESP_API_SOURCES} ${EMBED_OUT})
target_include_directories(aeroresp_api PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(aeroresp_api PUBLIC VALIJSON_USE_EXCEPTIONS=1)
target_link_libraries(aeroresp_api PUBLIC aeroresp_core nlohmann_json::nlohmann_json valijson)
aeroresp_speed_up(aeroresp_api PCH <nlohmann/json.hpp> <Eigen/Core> <algorithm> <cmath> <optional>
                  <string> <string_view> <vector>)
# 3.8 MB of string literals, rebuilt whenever a schema, example or dashboard file changes: alone.
set_source_files_properties(${EMBED_OUT} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON
                            SKIP_PRECOMPILE_HEADERS ON)
