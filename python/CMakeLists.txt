# The `sinew` Python module (pybind11 and NumPy from Debian: python3-pybind11, pybind11-dev,
# python3-numpy; docs/library.md). Built into <build>/python/ (PYTHONPATH=<build>/python
# imports it from the build tree) and installed into P/lib/python3.X/site-packages/.
# python_model.cpp holds the model (it includes the compiler's headers); sinew_python.cpp,
# the only file that includes pybind11, holds the bindings. The analyses run in-process: the
# module links the program's commands (sinew_cli, compiler/cli/analyses.h). sinew.run() runs
# the program itself: <build>/sinew from the build tree, P/bin/sinew installed.
# Debian's interpreter, whose python3-numpy and python3-pybind11 these are, unless told
# otherwise: a python earlier in PATH (pyenv's, a virtual environment) may have neither.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

# The module is a shared object: what it links must be position-independent code. It links
# the commands' library, the compiler and the runtime (of sinew_cli's other dependencies, the
# paper reproductions and the embedded check, no object is used: the linker takes none, and
# --as-needed, gcc's default on Debian, drops their shared libraries).
set_target_properties(sinew_runtime sinew_compiler sinew_cli PROPERTIES
                      POSITION_INDEPENDENT_CODE ON)

# NO_EXTRAS: no link-time optimisation (pybind11 adds -flto in Release otherwise: a slow link)
pybind11_add_module(sinew_python MODULE NO_EXTRAS sinew_python.cpp python_model.cpp)
set_target_properties(sinew_python PROPERTIES OUTPUT_NAME sinew
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_compile_options(sinew_python PRIVATE ${SINEW_WARNINGS})
target_link_libraries(sinew_python PRIVATE sinew_cli)
add_dependencies(sinew_python sinew)  # the program sinew.run() runs

set(SINEW_PYTHON_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages
    CACHE STRING "where `cmake --install` puts the Python module, under the prefix")
install(TARGETS sinew_python LIBRARY DESTINATION ${SINEW_PYTHON_DIR})

# The pytest tests (tests/python/), one CTest test each file.
if(SINEW_BUILD_TESTS)
  file(GLOB SINEW_PYTEST CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/python/test_*.py)
  foreach(file ${SINEW_PYTEST})
    get_filename_component(name ${file} NAME_WE)
    add_test(NAME Python.${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(Python.${name} PROPERTIES TIMEOUT 300 ENVIRONMENT
        "PYTHONPATH=${CMAKE_BINARY_DIR}/python;XDG_CACHE_HOME=${SINEW_TEST_CACHE}")
  endforeach()
endif()
if(SINEW_BUILD_TESTS)
  add_test(NAME Python.Installed
           COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${CMAKE_BINARY_DIR}
                   -DWORK=${CMAKE_BINARY_DIR}/python-installed -DPYTHON=${Python3_EXECUTABLE}
                   -DPYDIR=${SINEW_PYTHON_DIR} -P ${CMAKE_SOURCE_DIR}/tests/python/installed.cmake)
endif()
