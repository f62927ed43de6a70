# apps/: the two programs' main()s, each a thin shell over its library: `aeroresp` (the CLI, over
# aeroresp_api) and `aeroresp-server` (over aeroresp_server). They sit apart from the libraries so
# that a library folder holds no program; their binaries stay at build/api/ and build/server/,
# where scripts, tests and packaging find them.
add_executable(aeroresp ${CMAKE_CURRENT_SOURCE_DIR}/aeroresp_cli.cpp)
target_link_libraries(aeroresp PRIVATE aeroresp_api)
target_compile_definitions(aeroresp PRIVATE AERORESP_VERSION="${PROJECT_VERSION}")
set_target_properties(aeroresp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/api)
# The CLI is a process per job, so its start-up is part of every job's time: the C++ runtime
# linked in rather than loaded halves it (the dynamic loader's relocation of libstdc++ was
# about 2 ms of each run; docs/performance.md, "The CLI's start-up"). The C library stays
# shared, as Debian policy asks. Not in a sanitized build, whose runtimes interpose on the
# shared C++ library.
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  target_link_options(aeroresp PRIVATE -static-libstdc++ -static-libgcc)
endif()

add_executable(aeroresp-server ${CMAKE_CURRENT_SOURCE_DIR}/aeroresp_server_main.cpp)
target_link_libraries(aeroresp-server PRIVATE aeroresp_server)
set_target_properties(aeroresp-server PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/server)
