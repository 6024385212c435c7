# One folder per plugin; each builds a module NAME.so into the plugin folder.
foreach(plugin IN ITEMS core dynamic pattern_generator force)
  add_subdirectory(${plugin})
endforeach()
