include(GoogleTest)

# One GoogleTest binary per area: tests/unit/<area>_*_test.cpp -> fetrans_<area>_tests, and
# tests/integration/*.cpp -> fetrans_integration_tests. Building one area's tests
# (ninja fetrans_io_tests) compiles only that area's test files.
function(fetrans_add_test_binary name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/support")
  target_link_libraries(${name} PRIVATE fetrans_io GTest::gtest GTest::gtest_main
                        fetrans_compile_options)
  target_compile_definitions(${name} PRIVATE
    FETRANS_FIXTURE_DIR="${PROJECT_SOURCE_DIR}/data/fixtures"
    FETRANS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2")
endfunction()

file(GLOB FETRANS_UNIT_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp")
set(FETRANS_TEST_AREAS "")
foreach(test_file ${FETRANS_UNIT_TESTS})
  get_filename_component(stem "${test_file}" NAME_WE)
  string(REGEX REPLACE "_.*$" "" area "${stem}")
  list(APPEND FETRANS_TEST_AREAS ${area})
  list(APPEND FETRANS_TESTS_OF_${area} "${test_file}")
endforeach()
list(REMOVE_DUPLICATES FETRANS_TEST_AREAS)
foreach(area ${FETRANS_TEST_AREAS})
  fetrans_add_test_binary(fetrans_${area}_tests ${FETRANS_TESTS_OF_${area}})
endforeach()
# Tests of the command-line layer (tests/unit/cli_*_test.cpp) link the subcommands.
if(TARGET fetrans_cli_tests)
  target_link_libraries(fetrans_cli_tests PRIVATE fetrans_cli_commands)
endif()

file(GLOB FETRANS_INTEGRATION_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/integration/*.cpp")
if(FETRANS_INTEGRATION_TESTS)
  fetrans_add_test_binary(fetrans_integration_tests ${FETRANS_INTEGRATION_TESTS})
endif()

if(FETRANS_BUILD_CLI)
  add_subdirectory(cli)
endif()

# An outside project builds against the installed package with find_package(fetrans) (only where
# the install rules exist).
if(FETRANS_INSTALL)
  add_test(NAME install.find_package_consumer
           COMMAND "${CMAKE_COMMAND}"
                   -DFETRANS_BUILD_DIR=${PROJECT_BINARY_DIR}
                   -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work
                   -DGENERATOR=${CMAKE_GENERATOR}
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake")
  set_tests_properties(install.find_package_consumer PROPERTIES TIMEOUT 300)
endif()

# A missing dependency stops configuration with one line naming the package to install.
add_test(NAME cmake.missing_dependency_is_named
         COMMAND "${CMAKE_COMMAND}" -S "${PROJECT_SOURCE_DIR}" -B "${CMAKE_CURRENT_BINARY_DIR}/missing-dep"
                 -G "${CMAKE_GENERATOR}" -DCMAKE_DISABLE_FIND_PACKAGE_CLI11=ON -DFETRANS_BUILD_TESTS=OFF)
set_tests_properties(cmake.missing_dependency_is_named PROPERTIES
  PASS_REGULAR_EXPRESSION "fetrans: CLI11 2\\.1 not found: apt-get install libcli11-dev")
