# Warnings, CPU tuning and sanitizers for the project's own targets (not exported).

add_library(fetrans_compile_options INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(fetrans_compile_options INTERFACE -Wall -Wextra -Wpedantic)
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # gcc 12 reports false "may be used uninitialized" inside Eigen's AVX-512 kernels.
  target_compile_options(fetrans_compile_options INTERFACE -Wno-maybe-uninitialized)
endif()

if(FETRANS_NATIVE AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # The whole build shares one instruction set, so that Eigen's kernels and results agree
  # between the library, the CLI, the Python module and the tests.
  add_compile_options(-march=native)
endif()

if(FETRANS_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "fetrans: FETRANS_SANITIZE needs gcc or clang")
  endif()
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
