# One folder per plugin; each builds a module NAME.so into the plugin folder.
foreach(plugin IN ITEMS core dynamic pattern_generator force)
  sot_add_subdirectory_if_present(${plugin})
endforeach()
