# One GoogleTest executable per file in tests/unit/ (test_<area>_<topic>.cpp), so a broken
# area does not stop the others from building. Tests find the source tree through
# SINEW_SOURCE_DIR (specs, generated/, tests/error/).
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB SINEW_TEST_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
foreach(src ${SINEW_TEST_SRC})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${SINEW_WARNINGS})
  target_compile_definitions(${name} PRIVATE SINEW_BINARY_DIR="${CMAKE_BINARY_DIR}"
                             SINEW_SINEW_EXE="$<TARGET_FILE:sinew>")
  target_link_libraries(${name} PRIVATE sinew_examples sinew_compiler sinew_generated
                        GTest::gtest GTest::gtest_main)
  add_dependencies(${name} sinew)
  if(name MATCHES "^test_dynamics_mujoco")  # compares with MuJoCo (libmujoco-dev)
    sinew_link_mujoco(${name})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
