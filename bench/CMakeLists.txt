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

# The in-process JIT measurement (bench/jit_latency.cpp): only on request, since it links
# libclang-cpp and LLVM (Debian's libclang-cpp14, llvm-14-dev), which nothing else needs.
# Found by path: Debian's ClangConfig.cmake fails without every clang -dev package.
find_path(SINEW_CLANG_INCLUDE clang/Driver/Driver.h PATHS /usr/lib/llvm-14/include NO_DEFAULT_PATH)
find_library(SINEW_LIBCLANG_CPP NAMES clang-cpp libclang-cpp.so.14 PATHS /usr/lib/llvm-14/lib)
find_library(SINEW_LIBLLVM NAMES LLVM-14 LLVM PATHS /usr/lib/llvm-14/lib)
find_program(SINEW_CLANGXX NAMES clang++-14 clang++)
if(SINEW_CLANG_INCLUDE AND SINEW_LIBCLANG_CPP AND SINEW_LIBLLVM AND SINEW_CLANGXX)
  add_executable(jit_latency EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/jit_latency.cpp)
  target_include_directories(jit_latency PRIVATE ${CMAKE_SOURCE_DIR})
  target_include_directories(jit_latency SYSTEM PRIVATE ${SINEW_CLANG_INCLUDE})
  target_compile_definitions(jit_latency PRIVATE SINEW_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                             SINEW_CLANGXX="${SINEW_CLANGXX}")
  target_link_libraries(jit_latency PRIVATE ${SINEW_LIBCLANG_CPP} ${SINEW_LIBLLVM} ${CMAKE_DL_LIBS})
endif()
