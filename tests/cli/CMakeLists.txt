# CLI tests run the real executable (arguments must not contain "|"). fetrans_cli_test(NAME name
# ARGS ... [EXIT code] [STDOUT regex] [STDERR regex] [JSON path=regex...] [SETUP fixture]
# [REQUIRES fixtures...]): the command must exit with `code` (default 0) and its output must
# match the regexes; with JSON, stdout must be exactly one JSON document whose value at each
# path (keys and indices separated by "/"; an empty path is the whole document) matches. Tests
# that share files use ${FETRANS_CLI_SHARED} and CTest fixtures (SETUP makes them, REQUIRES
# waits for them).
set(FETRANS_CLI_SHARED "${CMAKE_CURRENT_BINARY_DIR}/shared")
function(fetrans_cli_test)
  cmake_parse_arguments(T "" "NAME;EXIT;STDOUT;STDERR;SETUP" "ARGS;REQUIRES;JSON" ${ARGN})
  if(NOT DEFINED T_EXIT)
    set(T_EXIT 0)
  endif()
  string(REPLACE ";" "|" args "${T_ARGS}")
  string(REPLACE ";" "|" json "${T_JSON}")
  add_test(NAME cli.${T_NAME}
           COMMAND "${CMAKE_COMMAND}" "-DEXE=$<TARGET_FILE:fetrans_cli>" "-DARGS=${args}"
                   "-DEXPECT_EXIT=${T_EXIT}" "-DEXPECT_STDOUT=${T_STDOUT}"
                   "-DEXPECT_STDERR=${T_STDERR}" "-DEXPECT_JSON=${json}" "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${T_NAME}"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/check_command.cmake")
  if(T_SETUP)
    set_tests_properties(cli.${T_NAME} PROPERTIES FIXTURES_SETUP ${T_SETUP})
  endif()
  if(T_REQUIRES)
    set_tests_properties(cli.${T_NAME} PROPERTIES FIXTURES_REQUIRED "${T_REQUIRES}")
  endif()
endfunction()

file(GLOB FETRANS_CLI_TEST_FILES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_tests.cmake")
foreach(test_file ${FETRANS_CLI_TEST_FILES})
  include(${test_file})
endforeach()
