# server/: the HTTP service: http/ (routes, options), store/ (jobs and cache on sqlite/ or postgresql/),
# worker/ (the pool and the worker processes).
find_package(Threads REQUIRED)
# Debian's cpp-httplib is the split build: the implementation is in libcpp-httplib, compiled
# with OpenSSL, zlib and brotli support, so every includer must see the same macros (they change
# the class layouts).
find_library(HTTPLIB_LIBRARY cpp-httplib REQUIRED)
# yaml-cpp turns the embedded api/openapi.yaml into GET /v1/openapi.json.
find_package(yaml-cpp REQUIRED)
# Debian's libpq (libpq-dev) for the PostgreSQL store shared by many nodes.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)
file(GLOB_RECURSE AERORESP_SERVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(aeroresp_server STATIC ${AERORESP_SERVER_SOURCES})
target_include_directories(aeroresp_server PUBLIC ${PROJECT_SOURCE_DIR} ${HTTPLIB_INCLUDE_DIR})
target_compile_definitions(aeroresp_server PUBLIC CPPHTTPLIB_OPENSSL_SUPPORT
                           CPPHTTPLIB_ZLIB_SUPPORT CPPHTTPLIB_BROTLI_SUPPORT)
target_link_libraries(aeroresp_server PUBLIC aeroresp_api SQLite::SQLite3 Threads::Threads
                      ${HTTPLIB_LIBRARY} yaml-cpp PkgConfig::LIBPQ)
aeroresp_speed_up(aeroresp_server PCH <httplib.h> <nlohmann/json.hpp> <chrono> <memory> <mutex>
                  <optional> <string> <string_view> <thread> <vector>)
