# install + export, so that an outside project can find_package(fetrans) and link
# fetrans::fetrans (headers) and fetrans::fetrans_io (compiled part).

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/fetrans" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(TARGETS fetrans_headers fetrans_io EXPORT fetransTargets
        ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
        INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
if(FETRANS_BUILD_CLI)
  install(TARGETS fetrans_cli RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()

set(FETRANS_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/fetrans")
install(EXPORT fetransTargets NAMESPACE fetrans:: DESTINATION "${FETRANS_CMAKE_DIR}")
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/fetransConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/fetransConfig.cmake" INSTALL_DESTINATION "${FETRANS_CMAKE_DIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/fetransConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/fetransConfig.cmake"
              "${PROJECT_BINARY_DIR}/fetransConfigVersion.cmake"
        DESTINATION "${FETRANS_CMAKE_DIR}")
