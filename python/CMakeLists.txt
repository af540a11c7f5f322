# The _core extension module of the fetrans Python package.
file(GLOB FETRANS_PYTHON_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
pybind11_add_module(_core ${FETRANS_PYTHON_SOURCES})
target_link_libraries(_core PRIVATE fetrans_io fetrans_compile_options)
install(TARGETS _core LIBRARY DESTINATION fetrans)
