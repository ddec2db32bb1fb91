# The installed module: `cmake --install` into a scratch prefix puts it under
# P/<SINEW_PYTHON_DIR>, it imports from there and finds the installed program P/bin/sinew.
# cmake -DBINARY_DIR=<build> -DWORK=<scratch dir> -DPYTHON=<python3> -DPYDIR=<site dir> -P installed.cmake
file(REMOVE_RECURSE "${WORK}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BINARY_DIR}" --prefix "${WORK}/prefix"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${WORK}/prefix/${PYDIR}" --unset=SINEW_EXE
                        ${PYTHON} -c "import sinew; print(sinew.__file__); print(sinew.program())"
                WORKING_DIRECTORY / RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(REAL_PATH "${WORK}/prefix" prefix)
if(NOT rc EQUAL 0 OR NOT out MATCHES "${prefix}/${PYDIR}/sinew[^\n]*\\.so\n${prefix}/bin/sinew\n")
  message(FATAL_ERROR "the installed module did not import from ${prefix}/${PYDIR} or did not "
                      "find ${prefix}/bin/sinew:\n${out}${err}")
endif()
file(REMOVE_RECURSE "${WORK}")
