# The GoogleTest suite: one executable per area, made of the files tests/unit/test_<word>_*.cpp
# whose first word maps to that area below (a new file joins its area by its name alone).
# Each executable links the whole of Sinew once, so fewer executables means fewer of the
# slowest build steps; gtest_discover_tests still makes one CTest test per test case, so a
# failure names its test. Tests find the source tree through SINEW_SOURCE_DIR (specs,
# generated/, tests/error/).
find_package(GTest REQUIRED)
include(GoogleTest)

# first word of the file name -> executable
set(SINEW_TEST_AREAS
  spec=test_spec
  codegen=test_codegen generated=test_codegen
  model=test_model kernels=test_model motors=test_model biped=test_model
  dynamics=test_dynamics
  runtime=test_runtime parallel=test_runtime
  cli=test_cli
  reproduce=test_reproduce linear=test_reproduce)

file(GLOB SINEW_TEST_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
set(SINEW_TEST_EXES "")
foreach(src ${SINEW_TEST_SRC})
  get_filename_component(file ${src} NAME_WE)
  string(REGEX REPLACE "^test_([a-z0-9]+).*" "\\1" word ${file})
  set(exe "")
  foreach(pair ${SINEW_TEST_AREAS})
    if(pair MATCHES "^${word}=(.*)$")
      set(exe ${CMAKE_MATCH_1})
    endif()
  endforeach()
  if(exe STREQUAL "")
    message(FATAL_ERROR "tests/unit/${file}.cpp: no test area for '${word}': name the file "
                        "test_<area>_<topic>.cpp with an area of SINEW_TEST_AREAS in "
                        "tests/CMakeLists.txt, or add one there")
  endif()
  list(APPEND SINEW_TEST_SRC_${exe} ${src})
  list(APPEND SINEW_TEST_EXES ${exe})
endforeach()
list(REMOVE_DUPLICATES SINEW_TEST_EXES)

# Where tests keep the shared objects the JIT compiles. The sanitizer build points this at the
# main build's cache (.ci/sanitize): the spawned compiler is not instrumented, so compiling the
# same kernels again would test nothing new.
set(SINEW_TEST_CACHE "${CMAKE_BINARY_DIR}/test-cache" CACHE PATH
    "kernel cache of the tests (JIT-compiled shared objects)")

# The test executables share one precompiled header, made with their own flags.
function(sinew_test_settings target)
  target_compile_options(${target} PRIVATE ${SINEW_WARNINGS})
  target_compile_definitions(${target} PRIVATE SINEW_BINARY_DIR="${CMAKE_BINARY_DIR}"
                             SINEW_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                             SINEW_SINEW_EXE="$<TARGET_FILE:sinew>"
                             SINEW_TEST_CACHE_DIR="${SINEW_TEST_CACHE}")
  target_link_libraries(${target} PRIVATE sinew_examples sinew_compiler sinew_generated
                        GTest::gtest GTest::gtest_main)
endfunction()
add_library(sinew_test_pch OBJECT unit/pch.cpp)
sinew_test_settings(sinew_test_pch)
sinew_precompile(sinew_test_pch <gtest/gtest.h> <ginac/ginac.h> <Eigen/Dense> <nlohmann/json.hpp>
                 <filesystem> <fstream> <random> ${SINEW_STD_HEADERS})

foreach(name ${SINEW_TEST_EXES})
  add_executable(${name} ${SINEW_TEST_SRC_${name}})
  sinew_test_settings(${name})
  if(SINEW_PCH)
    target_precompile_headers(${name} REUSE_FROM sinew_test_pch)
  endif()
  add_dependencies(${name} sinew)
  if(name STREQUAL "test_codegen")  # test_generated_embedded_check runs the libclang checker
    target_link_libraries(${name} PRIVATE sinew_embedded_check)
  endif()
  if(name STREQUAL "test_dynamics")  # test_dynamics_mujoco compares with MuJoCo (libmujoco-dev)
    sinew_link_mujoco(${name})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# The CMake package, used by an outside project (examples/consumer/, tests/package/consumer.cmake):
# install into a scratch prefix, configure, build and run the project, edit its spec and build
# again. Not in the sanitizer build: the consumer links the installed runtime, which there is
# instrumented, without the sanitizer flags; what it tests (the package) is the same in both.
if(NOT SINEW_SANITIZE)
  add_test(NAME Package.ConsumerProject
           COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${CMAKE_BINARY_DIR}
                   -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_BINARY_DIR}/package-consumer
                   -DCXX=${CMAKE_CXX_COMPILER} -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/package/consumer.cmake)
  set_tests_properties(Package.ConsumerProject PROPERTIES TIMEOUT 300)
endif()

# `sinew compile --mex` built with Octave's mkoctfile and called from octave-cli
# (tests/octave/mex.cmake). Off by default and in CI: Debian's octave and liboctave-dev are 64
# packages, 201 MB installed, and installing them took 113 s on the project's machine (docs/library.md).
option(SINEW_OCTAVE "Test the MEX gateway with Octave (needs octave and liboctave-dev)" OFF)
if(SINEW_OCTAVE)
  find_program(SINEW_MKOCTFILE mkoctfile REQUIRED)
  find_program(SINEW_OCTAVE_CLI octave-cli REQUIRED)
  add_test(NAME Octave.MexGateway
           COMMAND ${CMAKE_COMMAND} -DSINEW=$<TARGET_FILE:sinew>
                   -DSPEC=${CMAKE_SOURCE_DIR}/specs/double_pendulum_plus.yaml
                   -DWORK=${CMAKE_BINARY_DIR}/octave-mex
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/octave/mex.cmake)
  set_tests_properties(Octave.MexGateway PROPERTIES TIMEOUT 300)
endif()
