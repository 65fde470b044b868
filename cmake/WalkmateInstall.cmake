# Installs libwalkmate, its public headers, and a relocatable CMake package:
#   find_package(walkmate 0.1 REQUIRED)  ->  target walkmate::walkmate
include(CMakePackageConfigHelpers)
set(WALKMATE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/walkmate)

install(TARGETS walkmate EXPORT walkmateTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/walkmate DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT walkmateTargets NAMESPACE walkmate:: DESTINATION ${WALKMATE_CMAKE_DIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/walkmateConfig.cmake.in
  ${PROJECT_BINARY_DIR}/walkmateConfig.cmake INSTALL_DESTINATION ${WALKMATE_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/walkmateConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/walkmateConfig.cmake ${PROJECT_BINARY_DIR}/walkmateConfigVersion.cmake
  DESTINATION ${WALKMATE_CMAKE_DIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/maps/ DESTINATION ${CMAKE_INSTALL_DATADIR}/walkmate/maps)
