# Google Benchmark programs: speed targets live here, never in timed tests.
find_package(benchmark REQUIRED)
file(GLOB SINEW_BENCH_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${SINEW_BENCH_SRC})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${SINEW_WARNINGS})
  target_link_libraries(${name} PRIVATE sinew_examples sinew_compiler sinew_generated
                        benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE SINEW_BINARY_DIR="${CMAKE_BINARY_DIR}"
                             SINEW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  if(name STREQUAL "bench_biped")  # MuJoCo side by side (libmujoco-dev)
    sinew_link_mujoco(${name})
  endif()
endforeach()
