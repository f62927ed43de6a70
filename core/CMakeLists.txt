# The response core: pure computation (no I/O, threads or JSON).
file(GLOB_RECURSE AERORESP_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(aeroresp_core STATIC ${AERORESP_CORE_SOURCES})
target_include_directories(aeroresp_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aeroresp_core PUBLIC Eigen3::Eigen)
# FFTW (Debian libfftw3-dev) for the ensemble's kernel banks (core/numerics/real_fft.hpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
target_link_libraries(aeroresp_core PRIVATE PkgConfig::FFTW3)
aeroresp_speed_up(aeroresp_core PCH <Eigen/Dense> <algorithm> <cmath> <complex> <optional> <stdexcept>
                  <string> <vector>)
