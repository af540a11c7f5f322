# Finds every dependency; when one is missing, configuration stops with one line naming what to
# install (the Debian package, and the PyPI alternative where one exists).

function(fetrans_require package debian pypi)
  find_package(${package} ${ARGN} QUIET)
  if(NOT ${package}_FOUND)
    set(hint "apt-get install ${debian}")
    if(pypi)
      set(hint "${hint} (or: pip install ${pypi})")
    endif()
    string(REPLACE ";" " " wanted "${package} ${ARGN}")
    message(FATAL_ERROR "fetrans: ${wanted} not found: ${hint}")
  endif()
endfunction()

if(FETRANS_BUILD_PYTHON)
  find_package(Python 3.8 COMPONENTS Interpreter Development.Module QUIET)
  if(NOT Python_FOUND)
    message(FATAL_ERROR "fetrans: Python 3 headers not found: apt-get install python3-dev")
  endif()
  # PyPI's cmeel-eigen installs Eigen's CMake config under <site-packages>/cmeel.prefix: look
  # there too, after the system's Eigen, so that pip install works without libeigen3-dev.
  execute_process(COMMAND "${Python_EXECUTABLE}" -c
                  "import os, sys; print(';'.join(p + '/cmeel.prefix' for p in sys.path if os.path.isdir(p + '/cmeel.prefix')))"
                  OUTPUT_VARIABLE _fetrans_cmeel_prefixes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  list(APPEND CMAKE_SYSTEM_PREFIX_PATH ${_fetrans_cmeel_prefixes})
endif()

fetrans_require(Eigen3 libeigen3-dev cmeel-eigen 3.4 NO_MODULE)
fetrans_require(nlohmann_json nlohmann-json3-dev "" 3.9)
if(FETRANS_BUILD_CLI)
  fetrans_require(CLI11 libcli11-dev "" 2.1)
endif()
if(FETRANS_USE_OPENMP)
  fetrans_require(OpenMP "libomp-dev (clang) or gcc's libgomp" "" COMPONENTS CXX)
endif()
if(FETRANS_BUILD_TESTS)
  fetrans_require(GTest libgtest-dev "" 1.10)
endif()
if(FETRANS_BUILD_PYTHON)
  # Prefer the pybind11 of the Python that builds the module (pip's build environment).
  execute_process(COMMAND "${Python_EXECUTABLE}" -m pybind11 --cmakedir
                  OUTPUT_VARIABLE _fetrans_pybind11_dir OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET)
  if(_fetrans_pybind11_dir)
    set(pybind11_DIR "${_fetrans_pybind11_dir}" CACHE PATH "pybind11 CMake config" FORCE)
  endif()
  fetrans_require(pybind11 pybind11-dev pybind11 2.10 CONFIG)
endif()
