# Install rules: the allocation SDK (config, vehicle, allocation libraries and headers) and a CMake
# package, so that an out-of-tree geometry plugin does
#   find_package(mavstack REQUIRED)
#   target_link_libraries(my_geometry PRIVATE mavstack::allocation)
# Everything is in the component "sdk": `cmake --install <build> --component sdk --prefix <dir>`.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(MAVSTACK_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/mavstack)

# mavstack_config names its include folder relative to its source; exported targets need the build
# path only at build time (the install path comes from INCLUDES DESTINATION below).
get_target_property(mavstack_config_includes mavstack_config INTERFACE_INCLUDE_DIRECTORIES)
set_target_properties(mavstack_config PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "$<BUILD_INTERFACE:${mavstack_config_includes}>")

set_target_properties(mavstack_config PROPERTIES EXPORT_NAME config)
set_target_properties(mavstack_vehicle PROPERTIES EXPORT_NAME vehicle)
set_target_properties(mavstack_allocation PROPERTIES EXPORT_NAME allocation)

install(TARGETS mavstack_config mavstack_vehicle mavstack_allocation
  EXPORT mavstackTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT sdk
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT sdk
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY
    ${PROJECT_SOURCE_DIR}/components/common/config/include/
    ${PROJECT_SOURCE_DIR}/components/common/vehicle/include/
    ${PROJECT_SOURCE_DIR}/components/allocation/include/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT sdk)
install(EXPORT mavstackTargets NAMESPACE mavstack:: DESTINATION ${MAVSTACK_INSTALL_CMAKEDIR}
  COMPONENT sdk)

file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/mavstackConfig.cmake.in [=[
@PACKAGE_INIT@
include(CMakeFindDependencyMacro)
find_dependency(Eigen3 3.4 NO_MODULE)
find_dependency(yaml-cpp)
include("${CMAKE_CURRENT_LIST_DIR}/mavstackTargets.cmake")
check_required_components(mavstack)
]=])
configure_package_config_file(${CMAKE_CURRENT_BINARY_DIR}/mavstackConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/mavstackConfig.cmake INSTALL_DESTINATION ${MAVSTACK_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mavstackConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mavstackConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/mavstackConfigVersion.cmake
  DESTINATION ${MAVSTACK_INSTALL_CMAKEDIR} COMPONENT sdk)
