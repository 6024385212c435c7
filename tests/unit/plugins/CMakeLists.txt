# One folder of tests per plugin (core, dynamic, ...), each with its own CMakeLists.txt.
file(GLOB _sot_plugin_test_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT _sot_plugin_test_lists)
foreach(_list IN LISTS _sot_plugin_test_lists)
  get_filename_component(_dir ${_list} DIRECTORY)
  add_subdirectory(${_dir})
endforeach()
