# Install rules. `cmake --install <build> --prefix <dir>` gives
#   bin/mav                   the CLI; finds its data through lib/.. or bin/.. (mavstack::paths)  [runtime]
#   share/mavstack/           deploy/ as it is (qos/, vehicles/, processes/, deployments/, scenarios/,
#                             control/, ...), so the files' relative paths still hold             [runtime]
#   lib/libmavstack_*.so      the SDK: config, vehicle, common, allocation, idl, dds, runtime;
#                             shared, and mav links them too, so a plugin uses the host's copy    [sdk]
#   include/mavstack/         their headers, with the message types fastddsgen generated          [sdk]
#   lib/cmake/mavstack/       the package: find_package(mavstack) gives mavstack::<library>      [sdk]
# An out-of-tree geometry plugin links mavstack::allocation, a component plugin mavstack::runtime (and
# mavstack::common, mavstack::idl as it needs): tests/plugins/out_of_tree_geometry, out_of_tree_component.
# `--component sdk` alone is enough to build plugins; mav needs the sdk's libraries as well.
include(CMakePackageConfigHelpers)

set(MAVSTACK_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/mavstack)
set(MAVSTACK_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/mavstack)

# Target, exported name.
set(mavstack_sdk
  mavstack_config config  mavstack_vehicle vehicle  mavstack_common common  mavstack_allocation allocation
  mavstack_idl idl  mavstack_dds dds  mavstack_runtime runtime)
set(mavstack_sdk_targets)
while(mavstack_sdk)
  list(POP_FRONT mavstack_sdk target export_name)
  list(APPEND mavstack_sdk_targets ${target})
  # Include folders named relative to the source are wrapped so that the export names the installed
  # include/ (INCLUDES DESTINATION below) instead.
  get_target_property(includes ${target} INTERFACE_INCLUDE_DIRECTORIES)
  set(wrapped)
  foreach(dir ${includes})
    if(dir MATCHES "^\\$<")
      list(APPEND wrapped "${dir}")
    else()
      list(APPEND wrapped "$<BUILD_INTERFACE:${dir}>")
    endif()
  endforeach()
  # The build tree has the install layout (root CMakeLists.txt): lib/ beside bin/ and share/mavstack.
  # DEFINE_SYMBOL "": no <target>_EXPORTS definition (nothing uses it), so the objects are those of the
  # static build and ccache shares them.
  set_target_properties(${target} PROPERTIES
    EXPORT_NAME ${export_name}
    INTERFACE_INCLUDE_DIRECTORIES "${wrapped}"
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
    LIBRARY_OUTPUT_DIRECTORY ${MAVSTACK_BUILD_LIBDIR}
    INSTALL_RPATH "$ORIGIN"
    DEFINE_SYMBOL "")
endwhile()
set_target_properties(mav PROPERTIES INSTALL_RPATH "$ORIGIN/${MAVSTACK_BINDIR_TO_LIBDIR}")

install(TARGETS mav RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/deploy/ DESTINATION ${MAVSTACK_INSTALL_DATADIR} COMPONENT runtime)

install(TARGETS ${mavstack_sdk_targets}
  EXPORT mavstackTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT sdk NAMELINK_COMPONENT sdk
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY
    ${PROJECT_SOURCE_DIR}/components/common/config/include/
    ${PROJECT_SOURCE_DIR}/components/common/vehicle/include/
    ${PROJECT_SOURCE_DIR}/components/common/core/include/
    ${PROJECT_SOURCE_DIR}/components/allocation/include/
    ${PROJECT_SOURCE_DIR}/idl/include/
    ${PROJECT_SOURCE_DIR}/components/dds/include/
    ${PROJECT_SOURCE_DIR}/components/runtime/include/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT sdk)
# The message types' headers exist only in the build tree (idl/CMakeLists.txt runs fastddsgen there).
install(DIRECTORY ${PROJECT_BINARY_DIR}/idl/gen/mavstack/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mavstack COMPONENT sdk FILES_MATCHING PATTERN "*.h")
install(EXPORT mavstackTargets NAMESPACE mavstack:: DESTINATION ${MAVSTACK_INSTALL_CMAKEDIR}
  COMPONENT sdk)

file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/mavstackConfig.cmake.in [=[
@PACKAGE_INIT@
include(CMakeFindDependencyMacro)
find_dependency(Threads)
find_dependency(Eigen3 3.4 NO_MODULE)
find_dependency(yaml-cpp)
find_dependency(fastcdr)
find_dependency(fastrtps 2.9)
include("${CMAKE_CURRENT_LIST_DIR}/mavstackTargets.cmake")
# The installed data folder (QoS profiles, example deploy files) and mav, if the runtime was installed.
set(mavstack_DATA_DIR "@PACKAGE_MAVSTACK_INSTALL_DATADIR@")
set(mavstack_MAV_EXECUTABLE "@PACKAGE_CMAKE_INSTALL_BINDIR@/mav")
if(NOT EXISTS "${mavstack_MAV_EXECUTABLE}")
  unset(mavstack_MAV_EXECUTABLE)
endif()
check_required_components(mavstack)
]=])
configure_package_config_file(${CMAKE_CURRENT_BINARY_DIR}/mavstackConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/mavstackConfig.cmake INSTALL_DESTINATION ${MAVSTACK_INSTALL_CMAKEDIR}
  PATH_VARS MAVSTACK_INSTALL_DATADIR CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mavstackConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mavstackConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/mavstackConfigVersion.cmake
  DESTINATION ${MAVSTACK_INSTALL_CMAKEDIR} COMPONENT sdk)
