# sot_plugin(NAME SOURCES ... [LIBS ...]): an entity plugin, a module NAME.so that `loadPlugin NAME`
# finds on the plugin path. The one definition, used by this project and, installed with the
# exported package, by plugins built outside it (tests/example_plugin).
function(sot_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} MODULE ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES PREFIX "" CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON)
  target_link_libraries(${name} PRIVATE Sot::sot_graph ${ARG_LIBS})
  # Inside this project: into the build tree's plugin folder, installed, warnings as errors.
  if(PROJECT_NAME STREQUAL "StackOfTasks")
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SOT_PLUGIN_OUTPUT_DIR}
      INSTALL_RPATH "$ORIGIN/../..")
    sot_target_warnings(${name})
    install(TARGETS ${name} LIBRARY DESTINATION ${SOT_PLUGIN_INSTALL_DIR})
  endif()
endfunction()
