# The response core: pure computation (no I/O, threads or JSON).
file(GLOB_RECURSE AERORESP_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(aeroresp_core STATIC ${AERORESP_CORE_SOURCES})
target_include_directories(aeroresp_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aeroresp_core PUBLIC Eigen3::Eigen)
# FFTW (Debian libfftw3-dev) for the ensemble's kernel banks (core/numerics/real_fft.hpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
target_link_libraries(aeroresp_core PRIVATE PkgConfig::FFTW3)
# The FFTW wisdom of the kernel banks' transform lengths (core/numerics/fft_wisdom.hpp), written
# by planning each length up to 2^16 on the building machine (about 2 s of CPU with its
# compilation). Wisdom made here is safe on other processors (cmake/fft_wisdom_generator.cpp says
# why). Cross-compiled: no wisdom (every length is then planned at run time, as FFTW does
# without it).
set(AERORESP_FFT_WISDOM ${CMAKE_CURRENT_BINARY_DIR}/fft_wisdom_table.cpp)
if(CMAKE_CROSSCOMPILING)
  file(WRITE ${AERORESP_FFT_WISDOM} "#include \"core/numerics/fft_wisdom.hpp\"\nnamespace aeroresp::response {\n"
       "std::string_view embedded_fft_wisdom(std::size_t) { return {}; }\n}\n")
else()
  add_executable(fft_wisdom_generator ${PROJECT_SOURCE_DIR}/cmake/fft_wisdom_generator.cpp)
  target_link_libraries(fft_wisdom_generator PRIVATE PkgConfig::FFTW3)
  target_include_directories(fft_wisdom_generator PRIVATE ${PROJECT_SOURCE_DIR})
  add_custom_command(
    OUTPUT ${AERORESP_FFT_WISDOM}
    COMMAND fft_wisdom_generator ${AERORESP_FFT_WISDOM}
    DEPENDS fft_wisdom_generator
    COMMENT "Planning the kernel banks' FFT lengths (FFTW wisdom)"
    VERBATIM)
endif()
target_sources(aeroresp_core PRIVATE ${AERORESP_FFT_WISDOM})
set_source_files_properties(${AERORESP_FFT_WISDOM} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON
                            SKIP_PRECOMPILE_HEADERS ON)
aeroresp_speed_up(aeroresp_core PCH <Eigen/Dense> <algorithm> <cmath> <complex> <optional> <stdexcept>
                  <string> <vector>)
