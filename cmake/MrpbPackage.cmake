# The CMake package `mrpb`, in two places: installed under lib/cmake/mrpb, and in the build tree
# (its top folder), so that a plugin builds against a build of mrpb with
# -Dmrpb_DIR=<mrpb build folder> without installing it.
include(CMakePackageConfigHelpers)

set(MRPB_PACKAGE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/mrpb)
set_target_properties(mrpb_planner_api PROPERTIES EXPORT_NAME planner_api)
install(TARGETS mrpb_planner_api EXPORT mrpbTargets)
install(EXPORT mrpbTargets NAMESPACE mrpb:: DESTINATION ${MRPB_PACKAGE_INSTALL_DIR})
export(EXPORT mrpbTargets NAMESPACE mrpb:: FILE ${PROJECT_BINARY_DIR}/mrpbTargets.cmake)

write_basic_package_version_file(${PROJECT_BINARY_DIR}/mrpbConfigVersion.cmake
  COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/mrpbConfig.cmake.in
  ${PROJECT_BINARY_DIR}/mrpbConfig.cmake
  INSTALL_DESTINATION ${PROJECT_BINARY_DIR} INSTALL_PREFIX ${PROJECT_BINARY_DIR})
configure_file(${CMAKE_CURRENT_LIST_DIR}/MrpbPlannerPlugin.cmake
  ${PROJECT_BINARY_DIR}/MrpbPlannerPlugin.cmake COPYONLY)

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/mrpbConfig.cmake.in
  ${PROJECT_BINARY_DIR}/package/mrpbConfig.cmake INSTALL_DESTINATION ${MRPB_PACKAGE_INSTALL_DIR})
install(FILES ${PROJECT_BINARY_DIR}/package/mrpbConfig.cmake
  ${PROJECT_BINARY_DIR}/mrpbConfigVersion.cmake
  ${CMAKE_CURRENT_LIST_DIR}/MrpbPlannerPlugin.cmake
  DESTINATION ${MRPB_PACKAGE_INSTALL_DIR})
