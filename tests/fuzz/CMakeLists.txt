# libFuzzer targets (clang only; the top CMakeLists adds this directory when AERORESP_FUZZ=ON).
# scripts/fuzz configures the whole tree with -fsanitize=fuzzer-no-link,address,undefined so the
# libraries are instrumented; the target itself links libFuzzer's main.
add_executable(job_fuzzer job_fuzzer.cpp)
target_link_libraries(job_fuzzer PRIVATE aeroresp_api)
target_compile_options(job_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(job_fuzzer PRIVATE -fsanitize=fuzzer)

# Raw HTTP bytes against an in-process server on loopback.
add_executable(http_fuzzer http_fuzzer.cpp)
target_link_libraries(http_fuzzer PRIVATE aeroresp_server)
target_compile_options(http_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(http_fuzzer PRIVATE -fsanitize=fuzzer)

# Validates under small cost limits, then runs the job.
add_executable(run_job_fuzzer run_job_fuzzer.cpp)
target_link_libraries(run_job_fuzzer PRIVATE aeroresp_api)
target_compile_options(run_job_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(run_job_fuzzer PRIVATE -fsanitize=fuzzer)
