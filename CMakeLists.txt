cmake_minimum_required(VERSION 3.18)

# The version has one definition, in the library's header.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/fetrans/core/version.hpp" _fetrans_version_line
     REGEX "^#define FETRANS_VERSION_STRING ")
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" FETRANS_VERSION "${_fetrans_version_line}")
project(fetrans VERSION ${FETRANS_VERSION} LANGUAGES CXX
        DESCRIPTION "Emotional facial expression transfer with Input-Output Temporal RBMs")

set(_fetrans_top_level OFF)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(_fetrans_top_level ON)
endif()

option(FETRANS_BUILD_TESTS "Build the GoogleTest suite and the CLI tests" ${_fetrans_top_level})
option(FETRANS_BUILD_CLI "Build the fetrans command-line tool" ON)
option(FETRANS_BUILD_PYTHON "Build the _core Python extension module (pip install . sets it)" OFF)
option(FETRANS_BUILD_BENCHMARKS "Build the benchmark programs in bench/" OFF)
option(FETRANS_USE_OPENMP "Parallelise training and generation with OpenMP" ON)
option(FETRANS_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FETRANS_NATIVE "Compile for this machine's CPU (-march=native): faster, not portable" ON)
option(FETRANS_INSTALL "Generate the install and export rules" ${_fetrans_top_level})
option(FETRANS_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only; ./run fuzz)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(FetransDependencies)
include(FetransCompilerOptions)

# fetrans::fetrans: the header-only part (interface target).
add_library(fetrans_headers INTERFACE)
add_library(fetrans::fetrans ALIAS fetrans_headers)
set_target_properties(fetrans_headers PROPERTIES EXPORT_NAME fetrans)
target_include_directories(fetrans_headers INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(fetrans_headers INTERFACE cxx_std_17)
target_link_libraries(fetrans_headers INTERFACE Eigen3::Eigen nlohmann_json::nlohmann_json)
if(FETRANS_USE_OPENMP)
  target_link_libraries(fetrans_headers INTERFACE OpenMP::OpenMP_CXX)
endif()

# fetrans::fetrans_io: the compiled part (parsers, writers, everything not templated).
file(GLOB_RECURSE FETRANS_LIBRARY_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(fetrans_io STATIC ${FETRANS_LIBRARY_SOURCES})
add_library(fetrans::fetrans_io ALIAS fetrans_io)
target_link_libraries(fetrans_io PUBLIC fetrans_headers)
target_link_libraries(fetrans_io PRIVATE $<BUILD_INTERFACE:fetrans_compile_options>)

if(FETRANS_BUILD_CLI)
  # The subcommands go into a static library so that tests can link them; main.cpp alone
  # makes the executable.
  file(GLOB FETRANS_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tools/fetrans/*.cpp")
  list(REMOVE_ITEM FETRANS_CLI_SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/tools/fetrans/main.cpp")
  add_library(fetrans_cli_commands STATIC ${FETRANS_CLI_SOURCES})
  target_include_directories(fetrans_cli_commands PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/tools/fetrans")
  target_link_libraries(fetrans_cli_commands PUBLIC fetrans_io CLI11::CLI11
                        PRIVATE fetrans_compile_options)
  add_executable(fetrans_cli "${CMAKE_CURRENT_SOURCE_DIR}/tools/fetrans/main.cpp")
  set_target_properties(fetrans_cli PROPERTIES OUTPUT_NAME fetrans)
  target_link_libraries(fetrans_cli PRIVATE fetrans_cli_commands fetrans_compile_options)
endif()

if(FETRANS_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(FETRANS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(FETRANS_BUILD_BENCHMARKS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt")
  add_subdirectory(bench)
endif()

if(FETRANS_INSTALL)
  include(FetransInstall)
endif()

if(FETRANS_FUZZ)
  include(FetransFuzz)
endif()
