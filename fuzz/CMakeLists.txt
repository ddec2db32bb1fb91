# libFuzzer harnesses (docs/fuzzing.md). Not part of CI: configure a separate build with
#   CXX=clang++ CC=clang cmake -S . -B build-fuzz -G Ninja -DSINEW_FUZZ=ON \
#       -DSINEW_BUILD_TESTS=OFF -DSINEW_BUILD_BENCH=OFF
#   ninja -C build-fuzz fuzz_spec fuzz_eval_args
# Everything the harnesses call (compiler/ and runtime/, plus the eval command's argument
# handling) is compiled here again with -fsanitize=fuzzer-no-link,address,undefined; GiNaC,
# CLN and yaml-cpp are the system's (gcc, not instrumented).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SINEW_FUZZ=ON needs clang++ (libFuzzer): configure with "
                      "CXX=clang++ CC=clang, found ${CMAKE_CXX_COMPILER_ID}")
endif()

set(SINEW_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                     -fno-omit-frame-pointer -g)

add_library(sinew_fuzz_core STATIC ${SINEW_COMPILER_SRC} ${SINEW_RUNTIME_SRC}
            ${CMAKE_SOURCE_DIR}/compiler/cli/cmd_eval.cpp
            ${CMAKE_SOURCE_DIR}/compiler/cli/session.cpp
            ${CMAKE_SOURCE_DIR}/compiler/cli/cli_util.cpp)
target_include_directories(sinew_fuzz_core PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_options(sinew_fuzz_core PRIVATE ${SINEW_FUZZ_FLAGS})
target_compile_definitions(sinew_fuzz_core PUBLIC SINEW_CXX_COMPILER="${CMAKE_CXX_COMPILER}")
target_link_libraries(sinew_fuzz_core PUBLIC PkgConfig::GINAC yaml-cpp Eigen3::Eigen
                      nlohmann_json::nlohmann_json fmt::fmt NLopt::nlopt CLI11::CLI11
                      SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
                      SUNDIALS::sunlinsoldense ${CMAKE_DL_LIBS})

foreach(name fuzz_spec fuzz_eval_args)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE ${SINEW_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE sinew_fuzz_core)
endforeach()
