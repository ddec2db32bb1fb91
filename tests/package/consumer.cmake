# The CMake package from outside: installs this build into a scratch prefix, then configures,
# builds and runs examples/consumer/ (a copy, in WORK) against it, then edits the copy's spec
# and builds again, which must re-run the compiler (the program prints the changed potential).
# docs/library.md must quote the project's CMakeLists.txt and main.cpp as they are.
# cmake -DBINARY_DIR=<build> -DSOURCE_DIR=<source> -DWORK=<scratch dir> -DCXX=<compiler>
#       [-DLAUNCHER=<ccache>] -P consumer.cmake
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

# docs/library.md quotes the project's two files as they are
file(READ "${SOURCE_DIR}/docs/library.md" doc)
foreach(f CMakeLists.txt main.cpp)
  file(READ "${SOURCE_DIR}/examples/consumer/${f}" text)
  string(FIND "${doc}" "${text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "docs/library.md does not quote examples/consumer/${f} as it is")
  endif()
endforeach()

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(COPY "${SOURCE_DIR}/examples/consumer/" DESTINATION "${WORK}/src")
run("cmake --install" ${CMAKE_COMMAND} --install "${BINARY_DIR}" --prefix "${WORK}/prefix")
set(configure ${CMAKE_COMMAND} -S "${WORK}/src" -B "${WORK}/build" -G Ninja
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_CXX_COMPILER=${CXX})
if(LAUNCHER)
  list(APPEND configure -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run("configuring examples/consumer" ${configure})
run("building examples/consumer" ${CMAKE_COMMAND} --build "${WORK}/build")
run("running my_leg_demo" "${WORK}/build/my_leg_demo")
message(STATUS "${out}")
string(REGEX MATCH "U = [^ ]+" before "${out}")
if(NOT out MATCHES "checks passed" OR NOT before)
  message(FATAL_ERROR "my_leg_demo did not pass its checks:\n${out}")
endif()

# A changed spec re-runs the compiler at the next build.
file(READ "${WORK}/src/my_leg.yaml" spec)
string(REPLACE "m_t: {value: 1.5," "m_t: {value: 2.0," changed "${spec}")
if(changed STREQUAL spec)
  message(FATAL_ERROR "consumer.cmake: my_leg.yaml has no 'm_t: {value: 1.5,' to change")
endif()
file(WRITE "${WORK}/src/my_leg.yaml" "${changed}")
run("building examples/consumer after editing the spec" ${CMAKE_COMMAND} --build "${WORK}/build")
if(NOT out MATCHES "sinew: compiling my_leg.yaml")
  message(FATAL_ERROR "editing my_leg.yaml did not re-run the compiler:\n${out}")
endif()
run("running my_leg_demo" "${WORK}/build/my_leg_demo")
string(REGEX MATCH "U = [^ ]+" after "${out}")
if(after STREQUAL before)
  message(FATAL_ERROR "my_leg_demo prints ${after} with the thigh mass changed")
endif()
file(REMOVE_RECURSE "${WORK}")
