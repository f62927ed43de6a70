file(GLOB AERORESP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${AERORESP_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE aeroresp_api benchmark::benchmark benchmark::benchmark_main)
  if(name STREQUAL "store_bench")  # the job stores
    target_link_libraries(${name} PRIVATE aeroresp_server)
  endif()
endforeach()
