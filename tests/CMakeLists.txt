include(GoogleTest)

# One GoogleTest binary for all unit and integration tests: one link on a small machine.
file(GLOB FETRANS_TEST_SOURCES CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/integration/*.cpp")
add_executable(fetrans_tests ${FETRANS_TEST_SOURCES})
target_include_directories(fetrans_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/support")
target_link_libraries(fetrans_tests PRIVATE fetrans_io GTest::gtest GTest::gtest_main fetrans_compile_options)
target_compile_definitions(fetrans_tests PRIVATE
  FETRANS_FIXTURE_DIR="${PROJECT_SOURCE_DIR}/data/fixtures"
  FETRANS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(fetrans_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2")

if(FETRANS_BUILD_CLI)
  add_subdirectory(cli)
endif()

# An outside project builds against the installed package with find_package(fetrans).
add_test(NAME install.find_package_consumer
         COMMAND "${CMAKE_COMMAND}"
                 -DFETRANS_BUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake")
set_tests_properties(install.find_package_consumer PROPERTIES TIMEOUT 300)
