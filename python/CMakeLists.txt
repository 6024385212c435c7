# The Python package `sot` (docs/python.md): the native module sot._sot (pybind11, Debian's
# /usr/bin/python3) and the pure-Python modules beside it, assembled in build/python/sot so that
# PYTHONPATH=build/python imports it from the build tree; `cmake --install` puts it in
# lib/python3/dist-packages.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the package is built for (Debian's)")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)

set(SOT_PYTHON_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "where the build tree's package `sot` is")
set(SOT_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/sot)

pybind11_add_module(_sot MODULE src/sot_module.cc)
target_link_libraries(_sot PRIVATE Sot::sot_client Sot::sot_orb Sot::sot_graph Sot::sot_script Sot::idl_PathPlanner)
sot_target_warnings(_sot)
set_target_properties(_sot PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${SOT_PYTHON_DIR}/sot
  BUILD_RPATH "${PROJECT_BINARY_DIR}/lib"
  INSTALL_RPATH "$ORIGIN/../../..")

file(GLOB _sot_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sot/*.py)
set(_copied)
foreach(_source IN LISTS _sot_python_sources)
  get_filename_component(_name ${_source} NAME)
  add_custom_command(OUTPUT ${SOT_PYTHON_DIR}/sot/${_name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_source} ${SOT_PYTHON_DIR}/sot/${_name}
    DEPENDS ${_source})
  list(APPEND _copied ${SOT_PYTHON_DIR}/sot/${_name})
endforeach()
add_custom_target(sot_python ALL DEPENDS ${_copied} _sot)

install(TARGETS _sot LIBRARY DESTINATION ${SOT_PYTHON_INSTALL_DIR})
install(FILES ${_sot_python_sources} DESTINATION ${SOT_PYTHON_INSTALL_DIR})
