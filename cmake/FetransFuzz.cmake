# libFuzzer targets (FETRANS_FUZZ=ON, clang only): tests/fuzz/<name>_fuzz.cpp ->
# fetrans_fuzz_<name>, built with -fsanitize=fuzzer,address,undefined and linked against a
# fetrans_io instrumented for coverage and the same sanitizers. `./run fuzz` builds and runs them.
# Included at the end of the top CMakeLists.txt, once fetrans_io exists.

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "fetrans: FETRANS_FUZZ needs clang for libFuzzer (found "
                      "${CMAKE_CXX_COMPILER_ID}): configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "(apt-get install clang)")
endif()

set(_fetrans_fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined
                             -fno-omit-frame-pointer)
target_compile_options(fetrans_io PRIVATE -fsanitize=fuzzer-no-link ${_fetrans_fuzz_sanitizers})
target_link_options(fetrans_io INTERFACE -fsanitize=address,undefined)

file(GLOB _fetrans_fuzz_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/*_fuzz.cpp")
add_custom_target(fetrans_fuzz)
foreach(source ${_fetrans_fuzz_sources})
  get_filename_component(stem "${source}" NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" name "${stem}")
  add_executable(fetrans_fuzz_${name} "${source}")
  target_compile_options(fetrans_fuzz_${name} PRIVATE -fsanitize=fuzzer ${_fetrans_fuzz_sanitizers})
  target_link_options(fetrans_fuzz_${name} PRIVATE -fsanitize=fuzzer ${_fetrans_fuzz_sanitizers})
  target_link_libraries(fetrans_fuzz_${name} PRIVATE fetrans_io fetrans_compile_options)
  set_target_properties(fetrans_fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
  add_dependencies(fetrans_fuzz fetrans_fuzz_${name})
endforeach()
