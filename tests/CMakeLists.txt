# Every folder under tests/ that has a CMakeLists.txt (unit/graph, bench/solver, ...) is an
# area owned by the subject it tests; new areas need no change here.
file(GLOB _sot_test_lists CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt
  ${CMAKE_CURRENT_SOURCE_DIR}/*/*/CMakeLists.txt)
list(SORT _sot_test_lists)
foreach(_list IN LISTS _sot_test_lists)
  get_filename_component(_dir ${_list} DIRECTORY)
  file(RELATIVE_PATH _rel ${CMAKE_CURRENT_SOURCE_DIR} ${_dir})
  if(NOT _rel STREQUAL "example_plugin" AND NOT "tests/${_rel}" IN_LIST SOT_SKIP_DIRS)
    add_subdirectory(${_rel})
  endif()
endforeach()
