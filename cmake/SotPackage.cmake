# Exports the engine as a CMake package so that third-party plugins can use
#   find_package(StackOfTasks) and sot_plugin() / target_link_libraries(Sot::sot_graph).
include(CMakePackageConfigHelpers)
get_property(_sot_targets GLOBAL PROPERTY SOT_EXPORTED_TARGETS)
if(_sot_targets)
  export(EXPORT SotTargets NAMESPACE Sot:: FILE ${PROJECT_BINARY_DIR}/StackOfTasksTargets.cmake)
  install(EXPORT SotTargets NAMESPACE Sot:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/StackOfTasks)
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/StackOfTasksConfig.cmake.in
  ${PROJECT_BINARY_DIR}/StackOfTasksConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/StackOfTasks)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/StackOfTasksConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
# sot_plugin() beside the config, in the build tree as in the install tree.
configure_file(${PROJECT_SOURCE_DIR}/cmake/SotPlugin.cmake ${PROJECT_BINARY_DIR}/SotPlugin.cmake COPYONLY)
install(FILES ${PROJECT_BINARY_DIR}/StackOfTasksConfig.cmake ${PROJECT_BINARY_DIR}/StackOfTasksConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/SotPlugin.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/StackOfTasks)
