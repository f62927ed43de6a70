# apps/: the two programs' main()s, each a thin shell over its library: `aeroresp` (the CLI, over
# aeroresp_api) and `aeroresp-server` (over aeroresp_server). They sit apart from the libraries so
# that a library folder holds no program; their binaries stay at build/api/ and build/server/,
# where scripts, tests and packaging find them.
add_executable(aeroresp ${CMAKE_CURRENT_SOURCE_DIR}/aeroresp_cli.cpp)
target_link_libraries(aeroresp PRIVATE aeroresp_api)
target_compile_definitions(aeroresp PRIVATE AERORESP_VERSION="${PROJECT_VERSION}")
set_target_properties(aeroresp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/api)

add_executable(aeroresp-server ${CMAKE_CURRENT_SOURCE_DIR}/aeroresp_server_main.cpp)
target_link_libraries(aeroresp-server PRIVATE aeroresp_server)
set_target_properties(aeroresp-server PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/server)
