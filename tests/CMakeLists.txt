# Every folder under tests/ that has a CMakeLists.txt (unit/graph, bench/solver, ...) is an
# area owned by the subject it tests; new areas need no change here.
file(GLOB _sot_test_lists CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt
  ${CMAKE_CURRENT_SOURCE_DIR}/*/*/CMakeLists.txt)
list(SORT _sot_test_lists)
if(NOT SOT_BUILD_BENCHMARKS)
  message(STATUS "SOT_BUILD_BENCHMARKS is OFF: tests/bench/ is left out")
endif()
foreach(_list IN LISTS _sot_test_lists)
  get_filename_component(_dir ${_list} DIRECTORY)
  file(RELATIVE_PATH _rel ${CMAKE_CURRENT_SOURCE_DIR} ${_dir})
  if(_rel STREQUAL "example_plugin")
    continue()  # a project of its own, built against the exported package by a test
  endif()
  if(_rel MATCHES "^bench/" AND NOT SOT_BUILD_BENCHMARKS)
    continue()
  endif()
  add_subdirectory(${_rel})
endforeach()
