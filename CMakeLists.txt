cmake_minimum_required(VERSION 3.20)
# Release is -O2 without debug info: the code of RelWithDebInfo (same numbers, bit for bit) in a
# fraction of its build time (docs/build.md). Set before project() so that it is the default.
set(CMAKE_C_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "C flags of Release builds")
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "C++ flags of Release builds")
project(sinew VERSION 0.1.0 LANGUAGES C CXX)

# Sinew: spec (YAML) -> GiNaC -> optimised C++ kernels -> runtime solvers.
# Layout: compiler/ (spec, mechanism, model, codegen, cli), runtime/ (kernel model,
# solvers, analyses), generated/ (committed kernels of specs/), examples/ (paper
# reproductions), tests/, bench/.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SINEW_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SINEW_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(SINEW_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SINEW_PCH "Precompile the heavy third-party headers (GiNaC, Eigen, JSON, GoogleTest)" ON)
option(SINEW_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang only, docs/fuzzing.md)" OFF)

if(SINEW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)  # the gait optimisation (examples/four_bar_biped)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(NLopt REQUIRED)
find_package(Threads REQUIRED)
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)

set(SINEW_WARNINGS -Wall -Wextra -Wpedantic)

# Precompiled headers: GiNaC, Eigen, nlohmann/json, CLI11 and GoogleTest are most of what every
# file parses; a target's header set is parsed once per target instead of once per file.
function(sinew_precompile target)
  if(SINEW_PCH)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()
set(SINEW_STD_HEADERS <algorithm> <cmath> <functional> <map> <memory> <sstream> <stdexcept>
                      <string> <vector>)

# The source tree is the include root: #include "compiler/spec/spec_doc.h".
# Generated kernels are compiled with -Werror in tests/ (gcc and clang), see tests/CMakeLists.txt.

# ---- runtime: kernel model interface + solvers + analyses (no GiNaC) -----------------
file(GLOB_RECURSE SINEW_RUNTIME_SRC CONFIGURE_DEPENDS runtime/*.cpp)
add_library(sinew_runtime STATIC ${SINEW_RUNTIME_SRC})
# Installed, the headers are include/sinew/runtime/*.h of the prefix (the CMake package, below).
target_include_directories(sinew_runtime PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:include/sinew>)
target_compile_options(sinew_runtime PRIVATE ${SINEW_WARNINGS})
target_link_libraries(sinew_runtime PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                      NLopt::nlopt Threads::Threads ${CMAKE_DL_LIBS})
# runtime/dynamics/simulate.cpp integrates with CVODE; the SUNDIALS headers stay private.
target_link_libraries(sinew_runtime PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial
                      SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
sinew_precompile(sinew_runtime <Eigen/Dense> ${SINEW_STD_HEADERS})

# ---- compiler: spec -> Mechanism -> SymbolicModel -> KernelSet -> C++ ---------------
file(GLOB_RECURSE SINEW_COMPILER_SRC CONFIGURE_DEPENDS compiler/*.cpp)
list(FILTER SINEW_COMPILER_SRC EXCLUDE REGEX "compiler/cli/")
add_library(sinew_compiler STATIC ${SINEW_COMPILER_SRC})
target_include_directories(sinew_compiler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(sinew_compiler PRIVATE ${SINEW_WARNINGS})
# No path of the source tree reaches the program (compiler/program_files.h); only tests/ and
# bench/ get SINEW_SOURCE_DIR.
# The compiler the JIT spawns for a spec whose kernels are not linked in: clang++ where it is
# installed, since it compiles the large generated sources in 0.6-0.8 of gcc's time
# (bench/jit_latency.cpp; docs/codegen.md), else the compiler of this build. The sanitizer
# build (.ci/sanitize) sets it to the main build's: the spawned compiler is not instrumented
# either way, and the same compiler makes the same cache key, so both trees share one cache
# of JIT-compiled kernels. Private to the one file that reads it (compiler/codegen/jit.cpp).
find_program(SINEW_JIT_CLANGXX NAMES clang++ clang++-14)
if(SINEW_JIT_CLANGXX)
  set(sinew_jit_default "${SINEW_JIT_CLANGXX}")
else()
  set(sinew_jit_default "${CMAKE_CXX_COMPILER}")
endif()
set(SINEW_JIT_CXX "${sinew_jit_default}" CACHE FILEPATH "C++ compiler the JIT spawns")
target_compile_definitions(sinew_compiler PRIVATE SINEW_CXX_COMPILER="${SINEW_JIT_CXX}")
target_link_libraries(sinew_compiler PUBLIC sinew_runtime PkgConfig::GINAC yaml-cpp
                      nlohmann_json::nlohmann_json fmt::fmt)
sinew_precompile(sinew_compiler <ginac/ginac.h> <Eigen/Dense> <nlohmann/json.hpp>
                 ${SINEW_STD_HEADERS})

# ---- generated kernels of the specs in specs/ (committed; tests regenerate and diff) -
file(GLOB SINEW_GENERATED_SRC CONFIGURE_DEPENDS generated/*/*.cpp)
add_library(sinew_generated STATIC ${SINEW_GENERATED_SRC} generated/registry.cpp)
target_include_directories(sinew_generated PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${CMAKE_CURRENT_SOURCE_DIR}/generated)
target_compile_options(sinew_generated PRIVATE -Wall -Wextra -Werror)
target_link_libraries(sinew_generated PUBLIC sinew_runtime)

# ---- paper reproductions (examples/) --------------------------------------------------
file(GLOB_RECURSE SINEW_EXAMPLES_SRC CONFIGURE_DEPENDS examples/*.cpp)
# examples/consumer/ is an outside project (built against the installed tree by a test)
list(FILTER SINEW_EXAMPLES_SRC EXCLUDE REGEX "examples/consumer/")
add_library(sinew_examples STATIC ${SINEW_EXAMPLES_SRC})
target_compile_options(sinew_examples PRIVATE ${SINEW_WARNINGS})
target_link_libraries(sinew_examples PUBLIC sinew_compiler sinew_generated PkgConfig::IPOPT)
sinew_precompile(sinew_examples <ginac/ginac.h> <Eigen/Dense> <nlohmann/json.hpp>
                 ${SINEW_STD_HEADERS})

# ---- the embedded-readiness checker of generated kernels (libclang, libclang-14-dev) -----
# Its own library so that only the program, `sinew compile --check` and its tests link
# libclang; the libclang include path stays private (its header has no libclang type).
find_library(SINEW_LIBCLANG NAMES clang-14 clang HINTS /usr/lib/llvm-14/lib REQUIRED)
find_path(SINEW_LIBCLANG_INCLUDE clang-c/Index.h HINTS /usr/lib/llvm-14/include REQUIRED)
# Regenerates generated/ without linking it (tools/regenerate/regenerate.cpp); built on request.
add_executable(sinew_regenerate EXCLUDE_FROM_ALL tools/regenerate/regenerate.cpp)
target_compile_options(sinew_regenerate PRIVATE ${SINEW_WARNINGS})
target_link_libraries(sinew_regenerate PRIVATE sinew_compiler)

add_library(sinew_embedded_check STATIC tools/embedded_check/embedded_check.cpp)
target_include_directories(sinew_embedded_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(sinew_embedded_check SYSTEM PRIVATE ${SINEW_LIBCLANG_INCLUDE})
target_compile_options(sinew_embedded_check PRIVATE ${SINEW_WARNINGS})
target_link_libraries(sinew_embedded_check PRIVATE ${SINEW_LIBCLANG} nlohmann_json::nlohmann_json)
add_executable(sinew-embedded-check tools/embedded_check/main.cpp)
target_compile_options(sinew-embedded-check PRIVATE ${SINEW_WARNINGS})
target_link_libraries(sinew-embedded-check PRIVATE sinew_embedded_check)

# ---- the command-line program ---------------------------------------------------------
# Its commands are a library (everything of compiler/cli/ but main.cpp) that the Python module
# links too: the analyses (compiler/cli/analyses.h) run in-process there, with the program's
# options, JSON documents and messages. A module links only the objects it uses.
file(GLOB SINEW_CLI_SRC CONFIGURE_DEPENDS compiler/cli/*.cpp)
list(REMOVE_ITEM SINEW_CLI_SRC ${CMAKE_CURRENT_SOURCE_DIR}/compiler/cli/main.cpp)
add_library(sinew_cli STATIC ${SINEW_CLI_SRC})
target_compile_options(sinew_cli PRIVATE ${SINEW_WARNINGS})
target_link_libraries(sinew_cli PUBLIC sinew_examples sinew_compiler sinew_embedded_check
                      CLI11::CLI11)
sinew_precompile(sinew_cli <CLI/CLI.hpp> <ginac/ginac.h> <Eigen/Dense> <nlohmann/json.hpp>
                 ${SINEW_STD_HEADERS})
add_executable(sinew compiler/cli/main.cpp)
target_compile_options(sinew PRIVATE ${SINEW_WARNINGS})
target_link_libraries(sinew PRIVATE sinew_cli)

# ---- the program's run-time files and `cmake --install build --prefix P` -------------------
# The program reads specs/ (the reproductions) and examples/plot_figures.py from share/sinew/
# next to itself (compiler/program_files.h): P/bin/sinew reads P/share/sinew/. The build tree
# has the same layout, linked to the source tree so that an edited spec is read at once.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/sinew/examples)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/specs ${CMAKE_BINARY_DIR}/share/sinew/specs
     SYMBOLIC)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/examples/plot_figures.py
     ${CMAKE_BINARY_DIR}/share/sinew/examples/plot_figures.py SYMBOLIC)
install(TARGETS sinew EXPORT SinewTargets RUNTIME DESTINATION bin)
install(TARGETS sinew_runtime EXPORT SinewTargets ARCHIVE DESTINATION lib)
install(DIRECTORY runtime/ DESTINATION include/sinew/runtime FILES_MATCHING PATTERN "*.h")
install(DIRECTORY specs/ DESTINATION share/sinew/specs FILES_MATCHING PATTERN "*.yaml")
install(FILES examples/plot_figures.py DESTINATION share/sinew/examples)

# The CMake package (find_package(Sinew) in an outside project: Sinew::sinew, Sinew::runtime
# and sinew_add_model(), cmake/SinewAddModel.cmake; docs/library.md), in P/lib/cmake/Sinew/.
set_target_properties(sinew_runtime PROPERTIES EXPORT_NAME runtime)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/SinewConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/cmake/SinewConfig.cmake
                              INSTALL_DESTINATION lib/cmake/Sinew)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/SinewConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(EXPORT SinewTargets NAMESPACE Sinew:: DESTINATION lib/cmake/Sinew)
install(FILES ${CMAKE_BINARY_DIR}/cmake/SinewConfig.cmake
        ${CMAKE_BINARY_DIR}/cmake/SinewConfigVersion.cmake cmake/SinewAddModel.cmake
        DESTINATION lib/cmake/Sinew)

# MuJoCo (libmujoco-dev) for the programs that check or time against it. Debian 12's
# mujoco target names /usr/include/libqhull_r/, which only libqhull-dev provides (not a
# dependency, not needed by the headers): keep the include directories that exist.
function(sinew_link_mujoco target)
  find_package(mujoco REQUIRED)
  get_target_property(mujoco_dirs mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  set(mujoco_include "")
  foreach(dir ${mujoco_dirs})
    if(EXISTS "${dir}")
      list(APPEND mujoco_include "${dir}")
    endif()
  endforeach()
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES
                        "${mujoco_include}")
  target_link_libraries(${target} PRIVATE mujoco::mujoco)
endfunction()

if(SINEW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# The Python module (python/CMakeLists.txt). Not in the sanitizer build: an instrumented
# extension module only loads into a python started with libasan preloaded (LD_PRELOAD), and
# what it adds over the C++ suite is the binding, not memory errors in the code it calls.
option(SINEW_PYTHON "Build the sinew Python module (pybind11)" ON)
if(SINEW_PYTHON AND NOT SINEW_SANITIZE)
  add_subdirectory(python)
endif()
if(SINEW_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SINEW_FUZZ)
  add_subdirectory(fuzz)
endif()
